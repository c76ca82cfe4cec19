//! Gathering: one row per planned run — its axis values, status, peaks and the EN 1990 /
//! EN 14363 checks of its time series (the same analysis as `viaduct paper`), wall time and
//! host — written as `runs.csv`. The Python step (`python -m viaduct_sweep report`) reads it
//! for the Parquet table, the figures and the Markdown report.
//!
//! Columns: `name`, the axis columns, `status` (completed | failed | not run), `completed`,
//! `error`, `t_end_s` (s), `steps`, `iterations_mean`, `iterations_max`, `residual_max`,
//! `peak.<quantity>` (SI units: m, rad, m/s², N, 1), `check.<id>.value|limit|passed` (the
//! check's own unit, docs/sweep.md), `missing` (checks that could not be evaluated), and last
//! the two that differ between executors and machines: `wall_s` (s) and `host`.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

use serde_json::Value;

use super::file::Study;
use super::plan::{read_json, Plan, PlanEntry, OUTCOME_FILE};
use super::resources::{fmu_resource, named_file};
use crate::paper::analysis::{analyse, Focus, RunNumbers};
use crate::paper::matrix::ScenarioId;
use crate::paper::series::Series;

pub const TABLE_FILE: &str = "runs.csv";
/// Unit and meaning of each column of the table, for the figures and the report.
pub const COLUMNS_FILE: &str = "columns.json";

/// SI unit of a peak quantity by its name (`span2_mid.uy`, `car1.ay`, `wheels.Y_max`, …).
pub fn peak_unit(key: &str) -> &'static str {
    let q = key.rsplit('.').next().unwrap_or(key);
    match q {
        "uy" | "uz" | "uy_max_over_points" => "m",
        "rx" | "rz" => "rad",
        "ay" | "az" | "ay_max" | "az_max" => "m/s²",
        "y_over_q_2m" => "1",
        _ if q.starts_with('Y') || q.contains("_Y") || q == "track_shift_2m" => "N",
        _ => "",
    }
}

/// Column name → {unit, title} of the table's numeric columns.
pub fn columns(rows: &[Row]) -> serde_json::Map<String, Value> {
    let mut m = serde_json::Map::new();
    let mut put = |col: String, unit: &str, title: &str| {
        m.insert(col, serde_json::json!({"unit": unit, "title": title}));
    };
    put("speed_kmh".into(), "km/h", "train speed");
    put("t_end_s".into(), "s", "simulated time reached");
    put("wall_s".into(), "s", "wall time of the run");
    for r in rows {
        for k in r.numbers.peaks.keys() {
            put(format!("peak.{k}"), peak_unit(k), &format!("peak |{k}|"));
        }
        for c in &r.numbers.checks {
            put(format!("check.{}.value", c.id), &c.unit, &c.title);
            put(
                format!("check.{}.limit", c.id),
                &c.unit,
                &format!("limit: {}", c.source),
            );
        }
    }
    m
}

/// One gathered row.
pub struct Row {
    pub name: String,
    pub values: Vec<Value>,
    pub status: &'static str,
    pub completed: bool,
    pub error: String,
    pub summary: Option<Value>,
    pub numbers: RunNumbers,
    pub wall_s: Option<f64>,
    pub host: String,
}

/// Number of span N from a point name `span<N>_...`.
fn span_number(point: &str) -> Option<usize> {
    let rest = point.strip_prefix("span")?;
    let digits: String = rest.chars().take_while(|c| c.is_ascii_digit()).collect();
    digits.parse().ok()
}

/// Span length of `point`, m, from the bridge description the run's bridge FMU uses.
fn span_of(scenario: &Value, bridge: &str, point: &str) -> Result<f64, String> {
    let c = scenario["components"]
        .as_array()
        .and_then(|c| c.iter().find(|c| c["name"] == bridge))
        .ok_or_else(|| format!("no bridge component '{bridge}'"))?;
    let fmu = PathBuf::from(c["fmu"].as_str().unwrap_or_default());
    let text = match c["parameters"]["config"].as_str() {
        Some(name) => named_file(name, &fmu)?,
        None => {
            let iface: Value = serde_json::from_str(&fmu_resource(&fmu, "interface.json")?)
                .map_err(|e| format!("{}: interface.json: {e}", fmu.display()))?;
            let name = iface["config"].as_str().unwrap_or("las-piedras.json");
            fmu_resource(&fmu, name)?
        }
    };
    let cfg = bridge_fmu::config::BridgeConfig::from_json_str(&text, "bridge config")
        .map_err(|e| e.to_string())?;
    let spans = cfg.deck.spans_m;
    Ok(span_number(point)
        .and_then(|n| spans.get(n.wrapping_sub(1)).copied())
        .unwrap_or_else(|| spans.iter().copied().fold(0.0, f64::max)))
}

/// Peaks and checks of the series in `dir`.
fn numbers(study: &Study, dir: &Path, speed_kmh: f64) -> RunNumbers {
    let none = |m: String| RunNumbers {
        missing: vec![m],
        ..Default::default()
    };
    let s = match Series::read(&dir.join("timeseries.csv"), &|_| true) {
        Ok(s) if s.t.len() >= 2 => s,
        Ok(_) => return none("time series has fewer than two rows".into()),
        Err(e) => return none(e),
    };
    let f = &study.file.checks;
    let point = f.point.clone().or_else(|| {
        let mut p: Vec<String> = s
            .matching(&|n| n.contains(".monitor.") && n.ends_with(".uy"))
            .iter()
            .filter_map(|(n, _)| {
                let rest = n.split_once(".monitor.")?.1;
                Some(rest.strip_suffix(".uy")?.to_string())
            })
            .collect();
        p.sort();
        p.into_iter().next()
    });
    let has_bridge = point.is_some();
    let has_vehicle = !s.matching(&|n| n.contains(".monitor.car")).is_empty();
    let id = match (has_bridge, has_vehicle) {
        (true, true) => ScenarioId::CoupledIrregular,
        (true, false) => ScenarioId::MovingLoads,
        _ => ScenarioId::RigidIrregular,
    };
    let mut missing = Vec::new();
    let point = point.unwrap_or_default();
    let span_m = match f.span_m {
        Some(l) => l,
        None if has_bridge => {
            let scenario = read_json(&dir.join("scenario.json")).unwrap_or_default();
            span_of(&scenario, &study.file.components.bridge, &point).unwrap_or_else(|e| {
                missing.push(format!("span of {point} unknown ({e}): give checks.span_m"));
                f64::NAN
            })
        }
        None => f64::NAN,
    };
    // Static axle loads: the wheel loads at the start, where the train rests in equilibrium on
    // the track before the irregularities begin.
    let mut axle_loads = Vec::new();
    for k in 1.. {
        let l = s.ending(&format!("monitor.wheelset[{k}].Q_left"));
        let r = s.ending(&format!("monitor.wheelset[{k}].Q_right"));
        match (l, r) {
            (Some(l), Some(r)) => axle_loads.push(l[0].abs() + r[0].abs()),
            _ => break,
        }
    }
    let focus = Focus {
        point,
        span_m,
        // A study does not know the track's height: uy at rail level is reported as uy.
        rail_height_m: 0.0,
        car: f.car.unwrap_or(1),
        wheelset: f.wheelset.unwrap_or(1),
        // Nor the wheel/rail pair of the train that ran.
        flange_root: None,
    };
    let mut n = analyse(id, speed_kmh, &s, &focus, &axle_loads);
    n.missing.extend(missing);
    n
}

fn num(v: &Value, key: &str) -> Option<f64> {
    v.pointer(key).and_then(Value::as_f64)
}

/// Gather the row of one planned run.
pub fn row(study: &Study, e: &PlanEntry, axes: &[String]) -> Row {
    let summary = read_json(&e.dir.join("summary.json"));
    let outcome = read_json(&e.dir.join(OUTCOME_FILE));
    let completed = summary
        .as_ref()
        .is_some_and(|s| s["completed"] == Value::Bool(true));
    let error = summary
        .as_ref()
        .and_then(|s| s["error"].as_str().map(String::from))
        .or_else(|| {
            outcome
                .as_ref()
                .and_then(|o| o["error"].as_str().map(String::from))
        })
        .unwrap_or_default();
    let status = match (&summary, &outcome) {
        _ if completed && error.is_empty() => "completed",
        (None, None) => "not run",
        _ => "failed",
    };
    let speed = summary
        .as_ref()
        .and_then(|s| num(s, "/speed_kmh"))
        .or_else(|| e.values.get("speed_kmh").and_then(Value::as_f64))
        .unwrap_or(f64::NAN);
    let numbers = if summary.is_some() {
        numbers(study, &e.dir, speed)
    } else {
        RunNumbers::default()
    };
    Row {
        name: e.name.clone(),
        values: axes
            .iter()
            .map(|a| e.values.get(a).cloned().unwrap_or(Value::Null))
            .collect(),
        status,
        completed,
        error,
        numbers,
        wall_s: outcome
            .as_ref()
            .and_then(|o| num(o, "/wall_s"))
            .or_else(|| summary.as_ref().and_then(|s| num(s, "/wall_s"))),
        host: outcome
            .as_ref()
            .and_then(|o| o["host"].as_str().map(String::from))
            .unwrap_or_default(),
        summary,
    }
}

/// A CSV field: quoted when it holds a comma, quote or line break.
fn field(s: &str) -> String {
    if s.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

fn number(x: Option<f64>) -> String {
    match x {
        Some(v) if v.is_finite() => format!("{v}"),
        _ => String::new(),
    }
}

fn value_text(v: &Value) -> String {
    match v {
        Value::Null => String::new(),
        Value::String(s) => s.clone(),
        Value::Number(n) => number(n.as_f64()),
        other => other.to_string(),
    }
}

/// The table as CSV text.
pub fn table(axes: &[String], rows: &[Row]) -> String {
    let peaks: BTreeSet<&String> = rows.iter().flat_map(|r| r.numbers.peaks.keys()).collect();
    let checks: BTreeSet<&String> = rows
        .iter()
        .flat_map(|r| r.numbers.checks.iter().map(|c| &c.id))
        .collect();
    let mut head: Vec<String> = vec!["name".into()];
    head.extend(axes.iter().cloned());
    for h in [
        "status",
        "completed",
        "error",
        "t_end_s",
        "steps",
        "iterations_mean",
        "iterations_max",
        "residual_max",
    ] {
        head.push(h.into());
    }
    head.extend(peaks.iter().map(|p| format!("peak.{p}")));
    for c in &checks {
        for part in ["value", "limit", "passed"] {
            head.push(format!("check.{c}.{part}"));
        }
    }
    for h in ["missing", "wall_s", "host"] {
        head.push(h.into());
    }
    let mut out = head.iter().map(|h| field(h)).collect::<Vec<_>>().join(",") + "\n";
    for r in rows {
        let s = r.summary.clone().unwrap_or_default();
        let mut f: Vec<String> = vec![r.name.clone()];
        f.extend(r.values.iter().map(value_text));
        f.push(r.status.into());
        f.push(r.completed.to_string());
        f.push(r.error.clone());
        f.push(number(num(&s, "/t_end_s")));
        f.push(number(num(&s, "/coupling_stats/steps")));
        f.push(number(num(&s, "/coupling_stats/iterations_mean")));
        f.push(number(num(&s, "/coupling_stats/iterations_max")));
        f.push(number(num(&s, "/coupling_stats/residual_max")));
        for p in &peaks {
            f.push(number(r.numbers.peaks.get(*p).copied()));
        }
        let by_id: BTreeMap<&String, &crate::checks::Check> =
            r.numbers.checks.iter().map(|c| (&c.id, c)).collect();
        for c in &checks {
            match by_id.get(c) {
                Some(c) => {
                    f.push(number(Some(c.value)));
                    f.push(number(Some(c.limit)));
                    f.push(c.passed.to_string());
                }
                None => f.extend([String::new(), String::new(), String::new()]),
            }
        }
        f.push(r.numbers.missing.join("; "));
        f.push(number(r.wall_s));
        f.push(r.host.clone());
        out += &(f.iter().map(|x| field(x)).collect::<Vec<_>>().join(",") + "\n");
    }
    out
}

/// Counts by status.
pub struct Gathered {
    pub table: PathBuf,
    pub completed: usize,
    pub failed: Vec<(String, String)>,
    pub not_run: usize,
}

/// Gather every run of `plan` into `<out>/runs.csv`.
pub fn gather(study: &Study, plan: &Plan) -> Result<Gathered, String> {
    let rows: Vec<Row> = plan
        .runs
        .iter()
        .map(|e| row(study, e, &plan.axes))
        .collect();
    let path = plan.out.join(TABLE_FILE);
    std::fs::write(&path, table(&plan.axes, &rows))
        .map_err(|e| format!("{}: {e}", path.display()))?;
    let cols = plan.out.join(COLUMNS_FILE);
    let text = serde_json::to_string_pretty(&columns(&rows)).unwrap_or_default() + "\n";
    std::fs::write(&cols, text).map_err(|e| format!("{}: {e}", cols.display()))?;
    Ok(Gathered {
        table: path,
        completed: rows.iter().filter(|r| r.status == "completed").count(),
        failed: rows
            .iter()
            .filter(|r| r.status == "failed")
            .map(|r| (r.name.clone(), r.error.clone()))
            .collect(),
        not_run: rows.iter().filter(|r| r.status == "not run").count(),
    })
}
