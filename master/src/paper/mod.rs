//! `viaduct paper`: the paper's section 3 reproduced on the Las Piedras model — the scenario
//! matrix (1, 2a, 2b, 3a, 3b) at each speed, the safety and comfort checks of every run, the
//! figures 7 and 10–12, a table against the paper's numbers, and an optional speed sweep.
//! Writes `report.md` (with PNG figures) and `report.json` (every number) to the output
//! directory, the runs under `runs/<scenario>-<speed>/`.

pub mod analysis;
pub mod causes;
pub mod figures;
pub mod jobs;
pub mod matrix;
pub mod report;
pub mod series;
pub mod spectrum;
pub mod statics;
pub mod variants;

use std::path::{Path, PathBuf};
use std::sync::atomic::AtomicBool;
use std::time::Instant;

use analysis::{analyse, Focus, RunNumbers};
use matrix::{run_key, ScenarioId, Setup};
use serde::Serialize;

/// What to run.
#[derive(Clone, Debug)]
pub struct PaperOptions {
    pub out: PathBuf,
    /// Speeds of the full matrix, km/h.
    pub speeds: Vec<f64>,
    /// Speeds of the sweep, km/h (empty: no sweep).
    pub sweep: Vec<f64>,
    /// Scenarios run at the sweep speeds.
    pub sweep_ids: Vec<ScenarioId>,
    pub jobs: usize,
    pub templates: PathBuf,
    pub fmu_dir: PathBuf,
    /// Reduced setup (three-span bridge, one car, coarse step, short time).
    pub reduced: bool,
    pub focus_point: Option<String>,
    pub focus_car: Option<usize>,
    pub focus_wheelset: Option<usize>,
    pub verbose: bool,
    /// Keep every this many rows of each run's `timeseries.csv` once the report is written
    /// (1: all). The checks, peaks and figures use the full-rate series.
    pub decimate: usize,
    /// An earlier report's `report.json`: the table against the paper shows its values beside ours.
    pub previous: Option<PathBuf>,
    /// Rerun runs that finished earlier from the same inputs (see [`jobs`]).
    pub force: bool,
}

/// One run as reported.
#[derive(Clone, Debug, Serialize)]
pub struct RunRecord {
    pub key: String,
    pub scenario: String,
    pub description: String,
    pub speed_kmh: f64,
    /// Output directory relative to the report.
    pub dir: String,
    pub completed: bool,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub error: Option<String>,
    pub wall_s: f64,
    pub t_end_s: f64,
    pub steps: u64,
    pub iterations_mean: f64,
    pub numbers: RunNumbers,
}

/// Everything the report shows.
pub struct Outcome {
    pub report_md: PathBuf,
    pub report_json: PathBuf,
    pub runs: Vec<RunRecord>,
    pub all_completed: bool,
}

static NEVER: AtomicBool = AtomicBool::new(false);

fn one_car_train(dir: &Path) -> Result<PathBuf, String> {
    let mut train: serde_json::Value = serde_json::from_str(vehicle_fmu::train::ICE3_JSON)
        .map_err(|e| format!("shipped ice3.json: {e}"))?;
    let first = train["cars"][0].clone();
    train["cars"] = serde_json::json!([first]);
    let p = dir.join("one-car.json");
    std::fs::write(&p, serde_json::to_string_pretty(&train).unwrap_or_default())
        .map_err(|e| format!("{}: {e}", p.display()))?;
    Ok(p)
}

fn abs(p: &Path) -> PathBuf {
    if p.is_absolute() {
        p.to_path_buf()
    } else {
        std::env::current_dir().unwrap_or_default().join(p)
    }
}

/// Thin every `runs/*/timeseries.csv` to every `every`-th row (the last row kept), after the
/// analysis has read them at full rate.
fn decimate_runs(
    runs_dir: &Path,
    every: usize,
    verbose: bool,
) -> Result<(), Box<dyn std::error::Error + Send + Sync>> {
    let mut dirs: Vec<PathBuf> = std::fs::read_dir(runs_dir)
        .map_err(|e| format!("{}: {e}", runs_dir.display()))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.join("timeseries.csv").is_file())
        .collect();
    dirs.sort();
    let (mut before, mut after) = (0u64, 0u64);
    for d in dirs {
        let path = d.join("timeseries.csv");
        before += std::fs::metadata(&path).map(|m| m.len()).unwrap_or(0);
        crate::results::decimate_csv(&path, every)
            .map_err(|e| format!("{}: decimating: {e}", path.display()))?;
        after += std::fs::metadata(&path).map(|m| m.len()).unwrap_or(0);
    }
    if verbose {
        eprintln!(
            "time series decimated to every {every}th row: {:.1} MB -> {:.1} MB",
            before as f64 / 1e6,
            after as f64 / 1e6
        );
    }
    Ok(())
}

/// The speed of the figures, the table against the paper and the side-by-side runs: 350 km/h
/// (the paper's section 3.2) when run, else the highest speed.
pub fn report_speed(speeds: &[f64]) -> f64 {
    if speeds.contains(&350.0) {
        350.0
    } else {
        speeds.iter().copied().fold(f64::NAN, f64::max)
    }
}

/// The record of one finished (or failed) run: its numbers from its time series.
#[allow(clippy::too_many_arguments)]
fn record(
    key: &str,
    id: ScenarioId,
    description: &str,
    kmh: f64,
    dir: &Path,
    oc: Option<&jobs::Outcome>,
    focus: &Focus,
    axle_loads: &[f64],
) -> RunRecord {
    let ts = dir.join("timeseries.csv");
    let numbers = match series::Series::read(&ts, &|_| true) {
        Ok(s) if s.t.len() >= 2 => analyse(id, kmh, &s, focus, axle_loads),
        Ok(_) => RunNumbers {
            missing: vec!["time series has fewer than two rows".into()],
            ..Default::default()
        },
        Err(e) => RunNumbers {
            missing: vec![e],
            ..Default::default()
        },
    };
    let s = oc.and_then(|x| x.summary.as_ref());
    RunRecord {
        key: key.into(),
        scenario: id.label().into(),
        description: description.into(),
        speed_kmh: kmh,
        dir: format!("runs/{key}"),
        completed: oc.is_some_and(|x| x.error.is_none()),
        error: oc.and_then(|x| x.error.clone()),
        wall_s: oc.map(|x| x.wall_s).unwrap_or(0.0),
        t_end_s: s.map(|s| s.t_end_s).unwrap_or(0.0),
        steps: s.map(|s| s.coupling_stats.steps).unwrap_or(0),
        iterations_mean: s.map(|s| s.coupling_stats.iterations_mean).unwrap_or(0.0),
        numbers,
    }
}

/// Run the matrix (and sweep), analyse, write the report.
pub fn run(o: &PaperOptions) -> Result<Outcome, Box<dyn std::error::Error + Send + Sync>> {
    let wall = Instant::now();
    let out = abs(&o.out);
    let runs_dir = out.join("runs");
    std::fs::create_dir_all(&runs_dir)
        .map_err(|e| format!("{}: cannot create: {e}", runs_dir.display()))?;
    let reduced = if o.reduced {
        Some(matrix::Reduced {
            bridge_config: "test-3span.json".into(),
            train_config: one_car_train(&out)?,
            wheelsets: 4,
            // Before the bridge (x = 0), where the irregularities start (raised-cosine taper):
            // the train starts in equilibrium on a perfect track, as on the full model.
            x0_m: -5.0,
            step_s: 0.002,
            stop_s: 0.2,
        })
    } else {
        None
    };
    let setup = Setup {
        templates: abs(&o.templates),
        fmu_dir: abs(&o.fmu_dir),
        runs_dir: runs_dir.clone(),
        reduced,
    };
    for f in ["bridge.fmu", "vehicle.fmu"] {
        let p = setup.fmu_dir.join(f);
        if !p.is_file() {
            return Err(format!("{}: not found (run `viaduct pack` first)", p.display()).into());
        }
    }
    let focus = Focus {
        point: o
            .focus_point
            .clone()
            .unwrap_or_else(|| if o.reduced { "span2_mid" } else { "span11_mid" }.into()),
        span_m: 0.0,
        rail_height_m: 0.0,
        car: o.focus_car.unwrap_or(if o.reduced { 1 } else { 4 }),
        wheelset: o.focus_wheelset.unwrap_or(if o.reduced { 1 } else { 13 }),
        flange_root: None,
    };
    let statics = statics::evaluate(&setup, &focus.point)?;
    let focus = Focus {
        span_m: statics.span_m,
        rail_height_m: statics.rail_head_height_m,
        flange_root: {
            let origin = "train of the paper runs";
            match causes::flange_root(&causes::paper_train(o.reduced).0, origin) {
                Ok(j) => Some(j),
                Err(e) => {
                    eprintln!("paper: no flange-root analysis of the wheel forces: {e}");
                    None
                }
            }
        },
        ..focus
    };
    let axle_loads = setup.axle_loads()?;

    // The runs: matrix, then sweep (with 1 wherever 2b needs it), each (scenario, speed) once.
    let mut wanted: Vec<(ScenarioId, f64)> = Vec::new();
    let mut add = |id: ScenarioId, kmh: f64| {
        if !wanted.iter().any(|&(i, v)| i == id && v == kmh) {
            wanted.push((id, kmh));
        }
    };
    for &kmh in &o.speeds {
        for id in ScenarioId::ALL {
            add(id, kmh);
        }
    }
    for &kmh in &o.sweep {
        for &id in &o.sweep_ids {
            if id == ScenarioId::VirtualPath {
                add(ScenarioId::MovingLoads, kmh);
            }
            add(id, kmh);
        }
    }
    wanted.sort_by(|a, b| {
        (a.0.priority(), -a.1)
            .partial_cmp(&(b.0.priority(), -b.1))
            .unwrap_or(std::cmp::Ordering::Equal)
    });
    let mut job_list = Vec::new();
    for &(id, kmh) in &wanted {
        let dir = setup.run_dir(id, kmh);
        std::fs::create_dir_all(&dir)
            .map_err(|e| format!("{}: cannot create: {e}", dir.display()))?;
        let doc = setup.scenario(id, kmh)?;
        let file = dir.join("scenario.json");
        std::fs::write(&file, serde_json::to_string_pretty(&doc)? + "\n")
            .map_err(|e| format!("{}: {e}", file.display()))?;
        job_list.push(jobs::Job {
            key: run_key(id, kmh),
            scenario: file,
            out_dir: dir,
            after: if id == ScenarioId::VirtualPath {
                vec![run_key(ScenarioId::MovingLoads, kmh)]
            } else {
                vec![]
            },
        });
    }
    // Side-by-side runs at the report's speed (detailed train, low irregularity level).
    let report_kmh = report_speed(&o.speeds);
    let side = variants::side_by_side(report_kmh, o.reduced || !o.speeds.contains(&report_kmh));
    for v in &side {
        let dir = runs_dir.join(v.key());
        std::fs::create_dir_all(&dir)
            .map_err(|e| format!("{}: cannot create: {e}", dir.display()))?;
        let file = dir.join("scenario.json");
        std::fs::write(
            &file,
            serde_json::to_string_pretty(&v.scenario(&setup)?)? + "\n",
        )
        .map_err(|e| format!("{}: {e}", file.display()))?;
        job_list.push(jobs::Job {
            key: v.key(),
            scenario: file,
            out_dir: dir,
            after: vec![],
        });
    }
    let threads = o.jobs.max(1).min(job_list.len().max(1));
    if o.verbose {
        eprintln!(
            "paper: {} runs on {threads} threads, output in {}",
            job_list.len(),
            out.display()
        );
    }
    crate::commands::share_cores(threads);
    let outcomes = jobs::run_all(job_list, threads, &NEVER, o.verbose, o.force);

    let mut records = Vec::new();
    for &(id, kmh) in &wanted {
        let key = run_key(id, kmh);
        records.push(record(
            &key,
            id,
            id.describe(),
            kmh,
            &setup.run_dir(id, kmh),
            outcomes.iter().find(|x| x.key == key),
            &focus,
            &axle_loads,
        ));
    }
    for v in &side {
        let loads = match v.train {
            Some(t) if t == variants::DETAILED_TRAIN => variants::axle_loads(
                vehicle_fmu::train::ICE3_JSON,
                "vehicle-fmu/resources/ice3.json",
            )?,
            _ => axle_loads.clone(),
        };
        let key = v.key();
        let dir = runs_dir.join(&key);
        records.push(record(
            &key,
            v.id,
            &format!("{}, with {}", v.id.describe(), v.what),
            v.kmh,
            &dir,
            outcomes.iter().find(|x| x.key == key),
            &focus,
            &loads,
        ));
    }
    let all_completed = records.iter().all(|r| r.completed);
    let (md, json) = report::write(
        &out,
        o,
        &setup,
        &focus,
        &statics,
        &records,
        &wanted,
        &side,
        axle_loads.first().copied().unwrap_or(0.0),
        wall,
    )?;
    if o.decimate > 1 {
        decimate_runs(&runs_dir, o.decimate, o.verbose)?;
    }
    Ok(Outcome {
        report_md: md,
        report_json: json,
        runs: records,
        all_completed,
    })
}
