//! Numbers of one run for the report: peaks at the monitor point, the chosen car and wheel, and
//! the safety and comfort checks (crate::checks) from its time series.

use std::collections::BTreeMap;

use serde::Serialize;

use vehicle_fmu::contact::flange_root::ContactJump;

use super::matrix::ScenarioId;
use super::series::{max_abs, Series};
use crate::checks::{en14363, en1990, signal, Check};

/// What the report looks at.
#[derive(Clone, Debug, Serialize)]
pub struct Focus {
    /// Deck monitor point (e.g. `span11_mid`).
    pub point: String,
    /// Length of the span of that point, m (for the deflection limit).
    pub span_m: f64,
    /// Height of the rail heads above the deck axis, m: the monitor point lies on the axis
    /// (through the section's centroid); at rail level uy_rail = uy − h·rx.
    pub rail_height_m: f64,
    /// Car whose carbody acceleration is plotted (paper: coach 4).
    pub car: usize,
    /// Wheelset whose left wheel's lateral force is plotted (paper figure 12).
    pub wheelset: usize,
    /// Where the left wheel of the train's wheel/rail pair leaves its tread for the flange root
    /// (`vehicle_fmu::contact::flange_root`); the right wheel's is its mirror image (Δy < 0).
    pub flange_root: Option<ContactJump>,
}

/// Peaks and checks of one run.
#[derive(Clone, Debug, Default, Serialize)]
pub struct RunNumbers {
    /// Peak |value| by quantity, SI units (`point.uy` m, `car4.ay` m/s², `wheel.Y` N, …); the
    /// few signed values say so in their name (`wheelset13.dy_at_Y_left_peak`, m).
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
        let (uy, rx) = (
            s.ending(&format!("monitor.{}.uy", focus.point)),
            s.ending(&format!("monitor.{}.rx", focus.point)),
        );
        if let (Some(uy), Some(rx)) = (uy, rx) {
            let rail: Vec<f64> = uy
                .iter()
                .zip(rx)
                .map(|(u, r)| u - focus.rail_height_m * r)
                .collect();
            r.peaks
                .insert(format!("{}.uy_rail", focus.point), max_abs(&rail));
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

/// On which part of the profile the wheels run when their lateral forces peak: for the focus
/// wheelset, its shift Δy at the sample of the largest |Y_left| (signed, m), the largest |Y_left|
/// over the samples with the left contact on the tread (Δy below the flange-root jump), and the
/// time the left wheel spends past the jump (s); over all wheels, the largest |Y| with the wheel on
/// its tread (left: Δy < Δy_root; right, by the pair's mirror symmetry: Δy > −Δy_root).
fn flange_root_numbers(r: &mut RunNumbers, s: &Series, focus: &Focus, dt: Option<f64>) {
    let Some(root) = focus.flange_root.map(|j| j.dy_m()) else {
        return;
    };
    let tread_peak = |y: &[f64], d: &[f64], on_tread: &dyn Fn(f64) -> bool| {
        y.iter()
            .zip(d)
            .filter(|(_, &d)| on_tread(d))
            .fold(0.0f64, |m, (v, _)| m.max(v.abs()))
    };
    let k = focus.wheelset;
    let (y, d) = (
        s.ending(&format!("monitor.wheelset[{k}].Y_left")),
        s.ending(&format!("monitor.wheelset[{k}].dy")),
    );
    if let (Some(y), Some(d)) = (y, d) {
        let at_peak = y
            .iter()
            .enumerate()
            .fold(
                (0, 0.0f64),
                |b, (i, v)| if v.abs() > b.1 { (i, v.abs()) } else { b },
            )
            .0;
        if let Some(&dp) = d.get(at_peak) {
            r.peaks.insert(format!("wheelset{k}.dy_at_Y_left_peak"), dp);
        }
        r.peaks.insert(
            format!("wheelset{k}.Y_left_tread"),
            tread_peak(y, d, &|d| d < root),
        );
        if let Some(dt) = dt {
            let n = d.iter().filter(|&&d| d >= root).count();
            r.peaks
                .insert(format!("wheelset{k}.flange_root_s"), n as f64 * dt);
        }
    }
    let mut all: Option<f64> = None;
    for (name, d) in s.matching(&|n| n.contains(".monitor.wheelset[") && n.ends_with("].dy")) {
        let stem = &name[..name.len() - "dy".len()];
        let left = s.ending(&format!("{stem}Y_left"));
        let right = s.ending(&format!("{stem}Y_right"));
        if let (Some(l), Some(rt)) = (left, right) {
            let m = tread_peak(l, d, &|d| d < root).max(tread_peak(rt, d, &|d| d > -root));
            all = Some(all.map_or(m, |a: f64| a.max(m)));
        }
    }
    if let Some(m) = all {
        r.peaks.insert("wheels.Y_max_tread".into(), m);
    }
}

/// Largest |value| over columns, with the column's name.
fn largest<'a>(cols: impl Iterator<Item = (&'a str, f64)>) -> Option<(f64, String)> {
    cols.map(|(n, m)| (m, n.to_string()))
        .reduce(|a, b| if b.0 > a.0 { b } else { a })
}

/// Peaks and checks of the vehicle. Every peak is given unfiltered (key as is) and as EN 14363
/// processes it (key + `_filtered`: carbody accelerations band-passed 0.4–10 Hz, wheel forces
/// low-passed at 20 Hz, [`crate::checks::signal`]); the checks use the filtered signals when the
/// record is uniformly sampled (else the unfiltered ones, said in the check's note).
fn vehicle_numbers(r: &mut RunNumbers, s: &Series, focus: &Focus, axle_loads_n: &[f64], v: f64) {
    let dt = signal::uniform_step(&s.t);
    if dt.is_none() {
        r.missing
            .push("EN 14363 filters: time steps not uniform, checks on unfiltered signals".into());
    }
    let band = |c: &[f64]| dt.and_then(|dt| signal::carbody_acceleration(c, dt));
    let lowp = |c: &[f64]| dt.and_then(|dt| signal::wheel_force(c, dt));
    let put = |r: &mut RunNumbers, key: String, raw: &[f64], filtered: Option<Vec<f64>>| {
        r.peaks.insert(key.clone(), max_abs(raw));
        if let Some(f) = filtered {
            r.peaks.insert(format!("{key}_filtered"), max_abs(&f));
        }
    };
    for q in ["ay", "az"] {
        if let Some(c) = s.ending(&format!("monitor.car{}.{q}", focus.car)) {
            put(r, format!("car{}.{q}", focus.car), c, band(c));
        }
    }
    let k = focus.wheelset;
    if let Some(c) = s.ending(&format!("monitor.wheelset[{k}].Y_left")) {
        put(r, format!("wheelset{k}.Y_left"), c, lowp(c));
    }
    if let Some(d) = s.ending(&format!("monitor.wheelset[{k}].dy")) {
        r.peaks.insert(format!("wheelset{k}.dy"), max_abs(d));
    }
    flange_root_numbers(r, s, focus, dt);
    let cars =
        |q: &str| s.matching(&|n| n.contains(".monitor.car") && n.ends_with(&format!(".{q}")));
    for q in ["ay", "az"] {
        let cols = cars(q);
        let raw = largest(cols.iter().map(|(n, c)| (*n, max_abs(c))));
        let filtered: Option<(f64, String)> = if dt.is_some() {
            largest(
                cols.iter()
                    .filter_map(|(n, c)| band(c).map(|f| (*n, max_abs(&f)))),
            )
        } else {
            None
        };
        let Some((m, n)) = raw else {
            r.missing.push(format!("no carbody {q} columns"));
            continue;
        };
        r.peaks.insert(format!("cars.{q}_max"), m);
        if let Some((mf, _)) = &filtered {
            r.peaks.insert(format!("cars.{q}_max_filtered"), *mf);
        }
        if q == "ay" {
            let (value, note) = match &filtered {
                Some((mf, nf)) => (
                    *mf,
                    format!("largest over the cars ({nf}), 0.4–10 Hz band-pass"),
                ),
                None => (m, format!("largest over the cars ({n}), unfiltered")),
            };
            r.checks.push(en14363::carbody_lateral_check(value, note));
        } else {
            r.checks.push(en1990::vertical_comfort_check(
                m,
                format!("largest over the cars ({n}); unfiltered"),
            ));
        }
    }
    let ys = s.matching(&|n| n.ends_with("].Y_left") || n.ends_with("].Y_right"));
    if let Some(m) = ys.iter().map(|(_, c)| max_abs(c)).reduce(f64::max) {
        r.peaks.insert("wheels.Y_max".into(), m);
    }
    if dt.is_some() {
        if let Some(m) = ys
            .iter()
            .filter_map(|(_, c)| lowp(c).map(|f| max_abs(&f)))
            .reduce(f64::max)
        {
            r.peaks.insert("wheels.Y_max_filtered".into(), m);
        }
    }
    // Track-shift force per wheelset with its static axle load: the check on the 20 Hz low-passed
    // ΣY, the unfiltered value beside it.
    let mut raw_y: Vec<(usize, Vec<f64>, f64)> = Vec::new();
    for (kk, p) in axle_loads_n.iter().enumerate() {
        if let Some(c) = s.ending(&format!("monitor.wheelset[{}].sum_Y", kk + 1)) {
            raw_y.push((kk + 1, c.to_vec(), *p));
        }
    }
    let filtered_y: Option<Vec<(usize, Vec<f64>, f64)>> = raw_y
        .iter()
        .map(|(k, c, p)| lowp(c).map(|f| (*k, f, *p)))
        .collect();
    let raw_check = {
        let refs: Vec<(usize, &[f64], f64)> = raw_y
            .iter()
            .map(|(k, c, p)| (*k, c.as_slice(), *p))
            .collect();
        en14363::track_shift_check(&s.t, &refs, v)
    };
    let filtered_check = filtered_y.as_ref().and_then(|fy| {
        let refs: Vec<(usize, &[f64], f64)> =
            fy.iter().map(|(k, c, p)| (*k, c.as_slice(), *p)).collect();
        en14363::track_shift_check(&s.t, &refs, v)
    });
    if let Some(c) = &raw_check {
        r.peaks.insert("track_shift_2m_unfiltered".into(), c.value);
    }
    match filtered_check.or(raw_check) {
        Some(mut c) => {
            if filtered_y.is_some() {
                c.note.push_str("; ΣY low-passed at 20 Hz");
            }
            r.peaks.insert("track_shift_2m".into(), c.value);
            r.checks.push(c);
        }
        None => r.missing.push(format!(
            "track-shift force: {} wheelsets with sum_Y, record shorter than 2 m?",
            raw_y.len()
        )),
    }
    let yq: Vec<(String, Vec<f64>)> = s
        .matching(&|n| n.ends_with("].Y_over_Q_left") || n.ends_with("].Y_over_Q_right"))
        .into_iter()
        .map(|(n, c)| {
            let short = n.split_once(".monitor.").map(|x| x.1).unwrap_or(n);
            (short.to_string(), c.to_vec())
        })
        .collect();
    let yq_filtered: Option<Vec<(String, Vec<f64>)>> = yq
        .iter()
        .map(|(n, c)| lowp(c).map(|f| (n.clone(), f)))
        .collect();
    let raw_d = {
        let refs: Vec<(String, &[f64])> =
            yq.iter().map(|(n, c)| (n.clone(), c.as_slice())).collect();
        en14363::derailment_check(&s.t, &refs, v)
    };
    let filt_d = yq_filtered.as_ref().and_then(|f| {
        let refs: Vec<(String, &[f64])> =
            f.iter().map(|(n, c)| (n.clone(), c.as_slice())).collect();
        en14363::derailment_check(&s.t, &refs, v)
    });
    if let Some(c) = &raw_d {
        r.peaks.insert("y_over_q_2m_unfiltered".into(), c.value);
    }
    match filt_d.or(raw_d) {
        Some(mut c) => {
            if yq_filtered.is_some() {
                c.note.push_str("; Y/Q low-passed at 20 Hz");
            }
            r.peaks.insert("y_over_q_2m".into(), c.value);
            r.checks.push(c);
        }
        None => r.missing.push("derailment: no Y/Q columns".into()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn jump_at(dy: f64) -> ContactJump {
        ContactJump {
            dy_before_m: dy - 1e-5,
            dy_after_m: dy + 1e-5,
            gamma_before_rad: 0.125,
            gamma_after_rad: 0.30,
            jump_m: 0.011,
        }
    }

    /// Two wheelsets over 100 samples 1 ms apart. Wheelset 1 runs at Δy = 2 mm with Y_left
    /// = −8 kN and for samples 40–49 at 5.8 mm with −25 kN; wheelset 2 at Δy = −2 mm with
    /// Y_right = 9 kN and for samples 60–64 at −5.9 mm with 20 kN.
    fn series() -> Series {
        let n = 100;
        let t: Vec<f64> = (0..n).map(|i| i as f64 * 1e-3).collect();
        let on = |i: usize, a: usize, b: usize| (a..b).contains(&i);
        let col = |f: &dyn Fn(usize) -> f64| (0..n).map(f).collect::<Vec<f64>>();
        let w = |k: usize, q: &str| format!("vehicle.monitor.wheelset[{k}].{q}");
        Series::from_columns(
            t,
            vec![
                (
                    w(1, "dy"),
                    col(&|i| if on(i, 40, 50) { 5.8e-3 } else { 2e-3 }),
                ),
                (
                    w(1, "Y_left"),
                    col(&|i| if on(i, 40, 50) { -25e3 } else { -8e3 }),
                ),
                (w(1, "Y_right"), col(&|_| 3e3)),
                (
                    w(2, "dy"),
                    col(&|i| if on(i, 60, 65) { -5.9e-3 } else { -2e-3 }),
                ),
                (w(2, "Y_left"), col(&|_| -1e3)),
                (
                    w(2, "Y_right"),
                    col(&|i| if on(i, 60, 65) { 20e3 } else { 9e3 }),
                ),
            ],
        )
    }

    fn focus(root: Option<f64>) -> Focus {
        Focus {
            point: "p".into(),
            span_m: 1.0,
            rail_height_m: 0.0,
            car: 1,
            wheelset: 1,
            flange_root: root.map(jump_at),
        }
    }

    #[test]
    fn wheel_forces_are_split_by_the_flange_root_jump() {
        let mut r = RunNumbers::default();
        flange_root_numbers(&mut r, &series(), &focus(Some(4.875e-3)), Some(1e-3));
        let p = |k: &str| r.peaks[k];
        // The Y_left peak is taken at Δy = 5.8 mm, past the jump; on the tread it is 8 kN.
        assert_eq!(p("wheelset1.dy_at_Y_left_peak"), 5.8e-3);
        assert_eq!(p("wheelset1.Y_left_tread"), 8e3);
        assert!((p("wheelset1.flange_root_s") - 10e-3).abs() < 1e-15);
        // Over all wheels on their treads: wheelset 2's right wheel on its tread (9 kN) is the
        // largest; its 20 kN came at −5.9 mm, on the right wheel's flange root (mirror image).
        assert_eq!(p("wheels.Y_max_tread"), 9e3);
        // With the jump beyond every Δy the split is empty: the tread peaks are the peaks.
        let mut far = RunNumbers::default();
        flange_root_numbers(&mut far, &series(), &focus(Some(7e-3)), Some(1e-3));
        assert_eq!(far.peaks["wheelset1.Y_left_tread"], 25e3);
        assert_eq!(far.peaks["wheels.Y_max_tread"], 25e3);
        assert_eq!(far.peaks["wheelset1.flange_root_s"], 0.0);
        // Without a known jump nothing is claimed.
        let mut none = RunNumbers::default();
        flange_root_numbers(&mut none, &series(), &focus(None), Some(1e-3));
        assert!(none.peaks.is_empty());
    }
}
