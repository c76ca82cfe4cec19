//! report.md and report.json: runs, peaks, checks with their sources, the table against the
//! paper's numbers (section 3.2) with its computed explanations, the side-by-side runs, scenario
//! 3a examined, the figures and the speed sweep.
//!
//! - [`against_paper`] — the table against the paper and the sentences written from the numbers;
//! - [`plots`] — the figures;
//! - [`markdown`] — report.md.

pub mod against_paper;
pub mod markdown;
pub mod plots;

use std::path::{Path, PathBuf};
use std::time::Instant;

use serde_json::json;

use super::analysis::Focus;
use super::causes::{self, Causes};
use super::matrix::{ScenarioId, Setup};
use super::statics::Statics;
use super::variants::Variant;
use super::{PaperOptions, RunRecord};
pub use against_paper::{comparisons, previous_values, Comparison, Evidence};

pub(crate) type Res<T> = Result<T, Box<dyn std::error::Error + Send + Sync>>;

#[allow(clippy::too_many_arguments)]
pub fn write(
    out: &Path,
    o: &PaperOptions,
    setup: &Setup,
    focus: &Focus,
    st: &Statics,
    records: &[RunRecord],
    wanted: &[(ScenarioId, f64)],
    variants: &[Variant],
    axle_load_n: f64,
    wall: Instant,
) -> Res<(PathBuf, PathBuf)> {
    let fig_speed = super::report_speed(&o.speeds);
    let (figs, sweep_json) = plots::all(out, o, setup, focus, st, records, fig_speed)?;
    let causes = if fig_speed.is_finite() {
        causes::measure(setup, fig_speed, focus.car)
    } else {
        Causes::default()
    };
    // The sway of the car the paper monitors, of the train the vehicle runs used.
    let (train_text, train_type) = causes::paper_train(o.reduced);
    let sway = causes::carbody_sway(&train_text, train_type, "train of the paper runs").ok();
    let mut comps = if fig_speed.is_finite() {
        comparisons(&Evidence {
            records,
            focus,
            kmh: fig_speed,
            speeds: &o.speeds,
            reduced: o.reduced,
            statics: st,
            causes: &causes,
            sway: sway.as_ref(),
            axle_load_n,
        })
    } else {
        Vec::new()
    };
    if let Some(file) = &o.previous {
        let before = previous_values(file)?;
        for c in comps.iter_mut() {
            c.previous = before
                .iter()
                .find(|(q, _)| *q == c.quantity)
                .map(|(_, v)| *v);
        }
    }
    let wall_s = wall.elapsed().as_secs_f64();
    let n_checks: usize = st.checks.len()
        + records
            .iter()
            .map(|r| r.numbers.checks.len())
            .sum::<usize>();
    let n_failed: usize = st
        .checks
        .iter()
        .chain(records.iter().flat_map(|r| &r.numbers.checks))
        .filter(|c| !c.passed)
        .count();
    let missing: Vec<String> = records
        .iter()
        .flat_map(|r| {
            r.numbers
                .missing
                .iter()
                .map(move |m| format!("{}: {m}", r.key))
        })
        .collect();
    let report = json!({
        "setup": {
            "reduced": o.reduced,
            "speeds_kmh": o.speeds,
            "sweep_kmh": o.sweep,
            "sweep_scenarios": o.sweep_ids.iter().map(|i| i.label()).collect::<Vec<_>>(),
            "jobs": o.jobs,
            "templates": relative_to_cwd(&setup.templates),
            "fmu_dir": relative_to_cwd(&setup.fmu_dir),
            "focus": focus,
            "figure_speed_kmh": fig_speed,
            "timeseries_decimation": o.decimate,
        },
        "bridge": {
            "name": st.bridge, "config": st.config_origin, "modes": st.modes,
            "first_lateral_frequency_hz": st.first_lateral_hz, "focus_span_m": st.span_m,
            "rail_head_height_m": st.rail_head_height_m, "track_offset_m": st.track_offset_m,
        },
        "causes": causes,
        "carbody_sway": sway,
        "side_by_side": variants.iter().map(|v| json!({"key": v.key(), "against": v.base_key(), "what": v.what})).collect::<Vec<_>>(),
        "static_checks": st.checks,
        "irregularity": {"file": st.irregularity_file, "fit": st.irregularity_fit},
        "runs": records,
        "paper_comparison": {"speed_kmh": fig_speed, "rows": comps},
        "sweep": sweep_json,
        "figures": figs,
        "checks_summary": {"evaluated": n_checks, "failed": n_failed, "missing": missing},
        "notes": st.notes,
        "all_completed": records.iter().all(|r| r.completed),
        "runs_planned": wanted.len(),
        "wall_s": wall_s,
    });
    let json_path = out.join("report.json");
    std::fs::write(&json_path, serde_json::to_string_pretty(&report)? + "\n")?;
    let md = markdown::markdown(
        o,
        focus,
        st,
        records,
        &comps,
        &figs,
        wall_s,
        n_checks,
        n_failed,
        &missing,
        &markdown::Extras {
            causes: &causes,
            sway: sway.as_ref(),
            variants,
            kmh: fig_speed,
        },
    );
    let md_path = out.join("report.md");
    std::fs::write(&md_path, md)?;
    Ok((md_path, json_path))
}

/// A path as the report shows it: relative to the working directory when it lies below it (the
/// repository, for the documented commands), so a committed report names no machine's layout.
pub fn relative_to_cwd(p: &std::path::Path) -> String {
    let cwd = std::env::current_dir().unwrap_or_default();
    let shown = p.strip_prefix(&cwd).unwrap_or(p);
    let s = shown.display().to_string();
    if s.is_empty() {
        ".".into()
    } else {
        s
    }
}

#[cfg(test)]
mod relative_path_tests {
    use super::relative_to_cwd;

    #[test]
    fn paths_below_the_working_directory_are_shown_relative() {
        let cwd = std::env::current_dir().unwrap();
        assert_eq!(
            relative_to_cwd(&cwd.join("target").join("fmu")),
            "target/fmu"
        );
        assert_eq!(relative_to_cwd(&cwd), ".");
        // Outside the working directory the path stays as given.
        assert_eq!(
            relative_to_cwd(std::path::Path::new("/elsewhere/fmu")),
            "/elsewhere/fmu"
        );
    }
}
