//! Numbers of one run for the report: peaks at the monitor point, the chosen car and wheel, and
//! the safety and comfort checks (crate::checks) from its time series.

use std::collections::BTreeMap;

use serde::Serialize;

use super::matrix::ScenarioId;
use super::series::{max_abs, Series};
use crate::checks::{en14363, en1990, Check};

/// What the report looks at.
#[derive(Clone, Debug, Serialize)]
pub struct Focus {
    /// Deck monitor point (e.g. `span11_mid`).
    pub point: String,
    /// Length of the span of that point, m (for the deflection limit).
    pub span_m: f64,
    /// Car whose carbody acceleration is plotted (paper: coach 4).
    pub car: usize,
    /// Wheelset whose left wheel's lateral force is plotted (paper figure 12).
    pub wheelset: usize,
}

/// Peaks and checks of one run.
#[derive(Clone, Debug, Default, Serialize)]
pub struct RunNumbers {
    /// Peak |value| by quantity, SI units (`point.uy` m, `car4.ay` m/s², `wheel.Y` N, …).
    pub peaks: BTreeMap<String, f64>,
    pub checks: Vec<Check>,
    /// Checks that could not be evaluated, with the reason.
    pub missing: Vec<String>,
}

/// Evaluate the run of `id` at `speed_kmh` from its series.
pub fn analyse(
    id: ScenarioId,
    speed_kmh: f64,
    s: &Series,
    focus: &Focus,
    axle_loads_n: &[f64],
) -> RunNumbers {
    let mut r = RunNumbers::default();
    let v = speed_kmh / 3.6;
    if id.has_bridge() {
        for q in ["uy", "uz", "rx"] {
            match s.ending(&format!("monitor.{}.{q}", focus.point)) {
                Some(c) => {
                    r.peaks.insert(format!("{}.{q}", focus.point), max_abs(c));
                }
                None => r
                    .missing
                    .push(format!("no column monitor.{}.{q}", focus.point)),
            }
        }
        if let Some(&d) = r.peaks.get(&format!("{}.uy", focus.point)) {
            r.checks.push(en1990::lateral_deflection_check(
                d,
                focus.span_m,
                speed_kmh,
                format!(
                    "peak |uy| at {} (span {:.1} m), pier-top motion included (conservative)",
                    focus.point, focus.span_m
                ),
            ));
        }
        let all_uy = s.matching(&|n| n.contains(".monitor.span") && n.ends_with(".uy"));
        if let Some(m) = all_uy.iter().map(|(_, c)| max_abs(c)).reduce(f64::max) {
            r.peaks.insert("deck.uy_max_over_points".into(), m);
        }
    }
    if id == ScenarioId::Coupled {
        let rz = s.matching(&|n| n.contains(".track[") && n.ends_with("].rz"));
        match rz.iter().map(|(_, c)| max_abs(c)).reduce(f64::max) {
            Some(m) => {
                r.peaks.insert("track.rz".into(), m);
                r.checks.push(en1990::horizontal_rotation_check(
                    m,
                    speed_kmh,
                    "peak |track yaw| under the wheelsets on the perfect track (3a) = deck \
                     horizontal rotation where loaded"
                        .into(),
                ));
            }
            None => r
                .missing
                .push("horizontal rotation: no track[k].rz columns".into()),
        }
    }
    if id.has_vehicle() {
        vehicle_numbers(&mut r, s, focus, axle_loads_n, v);
    }
    r
}

fn vehicle_numbers(r: &mut RunNumbers, s: &Series, focus: &Focus, axle_loads_n: &[f64], v: f64) {
    let car_peak = |q: &str| -> Option<(f64, String)> {
        s.matching(&|n| n.contains(".monitor.car") && n.ends_with(&format!(".{q}")))
            .into_iter()
            .map(|(n, c)| (max_abs(c), n.to_string()))
            .reduce(|a, b| if b.0 > a.0 { b } else { a })
    };
    if let Some(c) = s.ending(&format!("monitor.car{}.ay", focus.car)) {
        r.peaks.insert(format!("car{}.ay", focus.car), max_abs(c));
    }
    if let Some(c) = s.ending(&format!("monitor.car{}.az", focus.car)) {
        r.peaks.insert(format!("car{}.az", focus.car), max_abs(c));
    }
    match car_peak("ay") {
        Some((m, n)) => {
            r.peaks.insert("cars.ay_max".into(), m);
            r.checks.push(en14363::carbody_lateral_check(
                m,
                format!("largest over the cars ({n})"),
            ));
        }
        None => r.missing.push("no carbody ay columns".into()),
    }
    match car_peak("az") {
        Some((m, n)) => {
            r.peaks.insert("cars.az_max".into(), m);
            r.checks.push(en1990::vertical_comfort_check(
                m,
                format!("largest over the cars ({n}); unfiltered"),
            ));
        }
        None => r.missing.push("no carbody az columns".into()),
    }
    let k = focus.wheelset;
    if let Some(c) = s.ending(&format!("monitor.wheelset[{k}].Y_left")) {
        r.peaks.insert(format!("wheelset{k}.Y_left"), max_abs(c));
    }
    let ys = s.matching(&|n| n.ends_with("].Y_left") || n.ends_with("].Y_right"));
    if let Some(m) = ys.iter().map(|(_, c)| max_abs(c)).reduce(f64::max) {
        r.peaks.insert("wheels.Y_max".into(), m);
    }
    // Track-shift force per wheelset with its static axle load.
    let mut sum_y = Vec::new();
    for (kk, p) in axle_loads_n.iter().enumerate() {
        if let Some(c) = s.ending(&format!("monitor.wheelset[{}].sum_Y", kk + 1)) {
            sum_y.push((kk + 1, c, *p));
        }
    }
    match en14363::track_shift_check(&s.t, &sum_y, v) {
        Some(c) => {
            r.peaks.insert("track_shift_2m".into(), c.value);
            r.checks.push(c);
        }
        None => r.missing.push(format!(
            "track-shift force: {} wheelsets with sum_Y, record shorter than 2 m?",
            sum_y.len()
        )),
    }
    let yq: Vec<(String, &[f64])> = s
        .matching(&|n| n.ends_with("].Y_over_Q_left") || n.ends_with("].Y_over_Q_right"))
        .into_iter()
        .map(|(n, c)| {
            let short = n.split_once(".monitor.").map(|x| x.1).unwrap_or(n);
            (short.to_string(), c)
        })
        .collect();
    match en14363::derailment_check(&s.t, &yq, v) {
        Some(c) => {
            r.peaks.insert("y_over_q_2m".into(), c.value);
            r.checks.push(c);
        }
        None => r.missing.push("derailment: no Y/Q columns".into()),
    }
}
