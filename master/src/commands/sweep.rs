//! `viaduct sweep STUDY.json [--out DIR] [--jobs N] [--executor local|dask] [--scheduler ADDR]
//! [--plan] [--gather]`: expand a study (docs/sweep.md) into independent runs, run those not yet
//! done — on local threads, or as Dask tasks through the Python driver `python -m viaduct_sweep`
//! — and gather every run's summary into `runs.csv`; the Python report step then writes
//! `runs.parquet`, the figures and `report.md`.

use std::path::{Path, PathBuf};
use std::process::Command;

use super::CmdResult;
use crate::study::execute::run_local;
use crate::study::gather::gather;
use crate::study::{expand, Plan, Study};

#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Executor {
    /// Child processes on this machine's threads.
    Local,
    /// Dask distributed tasks (python/viaduct_sweep), on a scheduler or a cluster it starts.
    Dask,
}

#[derive(clap::Args, Debug)]
pub struct SweepArgs {
    /// Study file (JSON, docs/sweep.md).
    pub study: PathBuf,
    /// Output directory [default: out/sweep/<study name>].
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Runs at once with the local executor [default: the number of cores].
    #[arg(long)]
    pub jobs: Option<usize>,
    /// Where the runs go.
    #[arg(long, value_enum, default_value = "local")]
    pub executor: Executor,
    /// Dask scheduler address (e.g. tcp://HOST:8786); without it the driver starts a
    /// cluster (--cluster).
    #[arg(long)]
    pub scheduler: Option<String>,
    /// Cluster the Dask driver starts when no scheduler is given: local, slurm or pbs.
    #[arg(long, default_value = "local", value_parser = ["local", "slurm", "pbs"])]
    pub cluster: String,
    /// Workers of the cluster the Dask driver starts [default: the number of cores].
    #[arg(long)]
    pub workers: Option<usize>,
    /// Only write the plan (plan.json and every run's scenario file), then stop.
    #[arg(long, conflicts_with = "gather")]
    pub plan: bool,
    /// Only gather the runs already on disk into the tables and the report.
    #[arg(long)]
    pub gather: bool,
    /// Skip the Python report step (Parquet, figures, report.md); runs.csv is still written.
    #[arg(long)]
    pub no_report: bool,
    /// Python with pandas, pyarrow, matplotlib (and dask for --executor dask) [default:
    /// $VIADUCT_PYTHON, else the repository's .venv, else python3].
    #[arg(long)]
    pub python: Option<PathBuf>,
    /// No progress lines.
    #[arg(long)]
    pub quiet: bool,
}

/// The Python interpreter for the driver and the report.
fn python(args: &SweepArgs) -> PathBuf {
    if let Some(p) = &args.python {
        return p.clone();
    }
    if let Some(p) = std::env::var_os("VIADUCT_PYTHON") {
        return PathBuf::from(p);
    }
    let venv = super::pack::workspace_root().join(".venv/bin/python");
    if venv.is_file() {
        return venv;
    }
    PathBuf::from("python3")
}

/// `python -m viaduct_sweep ARGS` with the repository's python/ on PYTHONPATH.
fn driver(py: &Path) -> Command {
    let pkg = super::pack::workspace_root().join("python");
    let mut path = std::ffi::OsString::from(pkg.as_os_str());
    if let Some(old) = std::env::var_os("PYTHONPATH") {
        path.push(":");
        path.push(old);
    }
    let mut c = Command::new(py);
    c.env("PYTHONPATH", path).arg("-m").arg("viaduct_sweep");
    c
}

fn status_text(s: std::io::Result<std::process::ExitStatus>, py: &Path) -> Result<(), String> {
    match s {
        Ok(s) if s.success() => Ok(()),
        Ok(s) => Err(format!("exited with {s}")),
        Err(e) => Err(format!("cannot start {}: {e}", py.display())),
    }
}

pub fn run(args: SweepArgs) -> CmdResult {
    let study = Study::load(&args.study)?;
    let runs = expand(&study)?;
    let out = args
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from("out/sweep").join(&study.file.name));
    let viaduct = std::env::current_exe().map_err(|e| format!("cannot locate viaduct: {e}"))?;
    let plan = Plan::locate(&study, &out, &runs, &viaduct);
    let plan_file = plan.write(&runs)?;
    let verbose = !args.quiet;
    if args.plan {
        println!(
            "plan: {} ({} runs, {} already done)",
            plan_file.display(),
            plan.runs.len(),
            plan.runs.iter().filter(|r| r.done).count()
        );
        return Ok(());
    }
    let py = python(&args);
    let mut exec_error = None;
    if !args.gather {
        match args.executor {
            Executor::Local => {
                let jobs = match args.jobs {
                    Some(0) => return Err("--jobs 0: need at least 1".into()),
                    Some(n) => n,
                    None => std::thread::available_parallelism()
                        .map(|n| n.get())
                        .unwrap_or(1),
                };
                super::share_cores(jobs);
                run_local(&plan, &viaduct, jobs, verbose);
            }
            Executor::Dask => {
                let mut c = driver(&py);
                c.arg("run").arg(&plan_file).arg("--no-gather");
                match &args.scheduler {
                    Some(a) => {
                        c.arg("--scheduler").arg(a);
                    }
                    None => {
                        c.arg("--cluster").arg(&args.cluster);
                        if let Some(w) = args.workers {
                            c.arg("--workers").arg(w.to_string());
                        }
                    }
                }
                if args.quiet {
                    c.arg("--quiet");
                }
                if let Err(e) = status_text(c.status(), &py) {
                    exec_error = Some(format!("Dask driver (python -m viaduct_sweep run): {e}"));
                }
            }
        }
    }
    let g = gather(&study, &plan)?;
    if verbose {
        eprintln!(
            "sweep: {} completed, {} failed, {} not run; table {}",
            g.completed,
            g.failed.len(),
            g.not_run,
            g.table.display()
        );
    }
    let mut report_error = None;
    if !args.no_report {
        let mut c = driver(&py);
        c.arg("report").arg(&plan_file);
        if let Err(e) = status_text(c.status(), &py) {
            report_error = Some(format!(
                "report step (python -m viaduct_sweep report {}) {e}; runs.csv is written; \
                 install tests/requirements.txt in that Python or give --python",
                plan_file.display()
            ));
        }
    }
    println!("table: {}", g.table.display());
    if report_error.is_none() && !args.no_report {
        println!("report: {}", plan.out.join("report.md").display());
    }
    let mut problems: Vec<String> = exec_error.into_iter().chain(report_error).collect();
    if !g.failed.is_empty() {
        let list: Vec<String> = g.failed.iter().map(|(n, e)| format!("{n}: {e}")).collect();
        problems.push(format!(
            "{} of {} runs failed: {}",
            g.failed.len(),
            plan.runs.len(),
            list.join("; ")
        ));
    }
    if g.not_run > 0 && !args.gather {
        problems.push(format!("{} runs not run", g.not_run));
    }
    if problems.is_empty() {
        Ok(())
    } else {
        Err(problems.join("\n").into())
    }
}
