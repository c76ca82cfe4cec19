//! Runs the matrix on all cores: one thread per job slot, each run in-process through
//! `commands::run::run_scenario` (its own FMU instances, which live on that thread). A job starts
//! when the jobs it depends on have finished (2b plays back the recording of 1); runs that others
//! need go first, then the longest.

use std::path::PathBuf;
use std::sync::atomic::AtomicBool;
use std::sync::{Condvar, Mutex};
use std::time::Instant;

use crate::commands::run::{run_scenario, Progress};
use crate::results::Summary;

/// One run to do.
#[derive(Clone, Debug)]
pub struct Job {
    pub key: String,
    pub scenario: PathBuf,
    pub out_dir: PathBuf,
    /// Keys of jobs that must have completed first.
    pub after: Vec<String>,
}

/// What a job left.
#[derive(Clone, Debug)]
pub struct Outcome {
    pub key: String,
    pub summary: Option<Summary>,
    /// Setup error, a failed dependency, or the run's own error.
    pub error: Option<String>,
    pub wall_s: f64,
}

struct State {
    pending: Vec<Job>,
    running: usize,
    done: Vec<Outcome>,
}

/// Run `jobs` (in the given order of preference) on `threads` threads.
pub fn run_all(jobs: Vec<Job>, threads: usize, stop: &AtomicBool, verbose: bool) -> Vec<Outcome> {
    let total = jobs.len();
    let state = Mutex::new(State {
        pending: jobs,
        running: 0,
        done: Vec::new(),
    });
    let cv = Condvar::new();
    let t0 = Instant::now();
    std::thread::scope(|s| {
        for _ in 0..threads.max(1) {
            s.spawn(|| loop {
                let job = {
                    let mut st = state.lock().unwrap_or_else(|e| e.into_inner());
                    loop {
                        if st.pending.is_empty() {
                            break None;
                        }
                        // First job whose dependencies are all finished.
                        let ready = st.pending.iter().position(|j| {
                            j.after.iter().all(|a| st.done.iter().any(|d| &d.key == a))
                        });
                        match ready {
                            Some(i) => {
                                st.running += 1;
                                break Some(st.pending.remove(i));
                            }
                            None if st.running == 0 => {
                                // Dependencies that will never finish (not in the list).
                                let j = st.pending.remove(0);
                                st.done.push(Outcome {
                                    key: j.key,
                                    summary: None,
                                    error: Some("dependency not scheduled".into()),
                                    wall_s: 0.0,
                                });
                            }
                            None => st = cv.wait(st).unwrap_or_else(|e| e.into_inner()),
                        }
                    }
                };
                let Some(job) = job else { break };
                let failed_dep = {
                    let st = state.lock().unwrap_or_else(|e| e.into_inner());
                    job.after.iter().find_map(|a| {
                        st.done
                            .iter()
                            .find(|d| &d.key == a)
                            .filter(|d| d.error.is_some())
                            .map(|d| d.key.clone())
                    })
                };
                if verbose {
                    eprintln!(
                        "paper: start {} ({:.0} s)",
                        job.key,
                        t0.elapsed().as_secs_f64()
                    );
                }
                let w = Instant::now();
                let outcome = match failed_dep {
                    Some(d) => Outcome {
                        key: job.key.clone(),
                        summary: None,
                        error: Some(format!("not run: {d} failed")),
                        wall_s: 0.0,
                    },
                    None => {
                        match run_scenario(&job.scenario, Some(&job.out_dir), Progress::Quiet, stop)
                        {
                            Ok(r) => Outcome {
                                key: job.key.clone(),
                                error: r.summary.error.clone(),
                                summary: Some(r.summary),
                                wall_s: w.elapsed().as_secs_f64(),
                            },
                            Err(e) => Outcome {
                                key: job.key.clone(),
                                summary: None,
                                error: Some(e.to_string()),
                                wall_s: w.elapsed().as_secs_f64(),
                            },
                        }
                    }
                };
                let mut st = state.lock().unwrap_or_else(|e| e.into_inner());
                st.running -= 1;
                if verbose {
                    eprintln!(
                        "paper: done  {} in {:.1} s{} [{}/{total}]",
                        outcome.key,
                        outcome.wall_s,
                        outcome
                            .error
                            .as_ref()
                            .map(|e| format!(" — ERROR: {e}"))
                            .unwrap_or_default(),
                        st.done.len() + 1
                    );
                }
                st.done.push(outcome);
                cv.notify_all();
            });
        }
    });
    state.into_inner().unwrap_or_else(|e| e.into_inner()).done
}
