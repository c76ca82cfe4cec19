//! The table against the paper's numbers (section 3.2) and the sentences that explain each row,
//! written from the measured values: every comparison and every cause quoted below is a number
//! of this report (a run, a side-by-side run, a spectrum, the bridge or the train that ran), so a
//! sentence changes when the numbers change.
//!
//! The band 0.8–1.25 (symmetric in ratio, 1/1.25 = 0.8) is the agreement we claim: the paper's
//! values are read as "of the order of" (≈ 0.05, ≈ 15 kN) or from its figures (9 mm), one
//! significant figure, i.e. ±20 % of reading. A row outside it names its measured cause.

use serde::Serialize;

use super::super::analysis::Focus;
use super::super::causes::{Causes, Sway};
use super::super::matrix::{run_key, speed_tag, ScenarioId};
use super::super::statics::Statics;
use super::super::RunRecord;
use super::Res;
use bridge_fmu::irregularity::{Component, ErriLevel, Psd, WavelengthBand};

/// Ratio band within which a row agrees with the paper (module docs).
pub const AGREEMENT: (f64, f64) = (0.8, 1.25);

/// The paper's lateral force of one wheel at 350 km/h, "≈ 15" kN (section 3.2, figure 12).
const PAPER_WHEEL_Y_KN: f64 = 15.0;

/// One row of the table against the paper.
#[derive(Clone, Debug, Serialize)]
pub struct Comparison {
    pub quantity: String,
    pub unit: String,
    /// The paper's value (or range) as it states it.
    pub paper: String,
    /// The paper's value used for the ratio (midpoint of a range).
    pub paper_value: f64,
    /// Our value (unfiltered: the paper states no filtering), the run it comes from.
    pub ours: Option<f64>,
    /// Our value as EN 14363 processes the signal (carbody 0.4–10 Hz, wheel force 20 Hz).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub ours_filtered: Option<f64>,
    pub ours_from: String,
    pub ratio: Option<f64>,
    /// Ratio inside [`AGREEMENT`].
    pub agrees: bool,
    pub comment: String,
    /// The same quantity in an earlier report (`viaduct paper --previous`), same unit.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub previous: Option<f64>,
}

/// What the sentences are computed from.
pub struct Evidence<'a> {
    pub records: &'a [RunRecord],
    pub focus: &'a Focus,
    /// Speed of the table, km/h (the paper's 350).
    pub kmh: f64,
    /// All matrix speeds (wheel forces are tabled at each).
    pub speeds: &'a [f64],
    pub reduced: bool,
    pub statics: &'a Statics,
    pub causes: &'a Causes,
    pub sway: Option<&'a Sway>,
    /// Static axle load of the train, N.
    pub axle_load_n: f64,
}

fn find<'a>(records: &'a [RunRecord], key: &str) -> Option<&'a RunRecord> {
    records.iter().find(|r| r.key == key)
}

/// Peak `q` of the matrix run (id, kmh).
pub fn peak(records: &[RunRecord], id: ScenarioId, kmh: f64, q: &str) -> Option<f64> {
    find(records, &run_key(id, kmh)).and_then(|r| r.numbers.peaks.get(q).copied())
}

fn peak_of(records: &[RunRecord], key: &str, q: &str) -> Option<f64> {
    find(records, key).and_then(|r| r.numbers.peaks.get(q).copied())
}

fn pct(a: f64, b: f64) -> String {
    format!("{:+.0} %", (a / b - 1.0) * 100.0)
}

/// σ(high)/σ(low) of the ERRI B176 alignment over the paper's 3–25 m band: √(A_high/A_low).
pub fn erri_sigma_ratio() -> f64 {
    let s = |level| {
        Psd::ErriB176 {
            level,
            component: Component::Alignment,
        }
        .band_variance(WavelengthBand::PAPER)
        .sqrt()
    };
    s(ErriLevel::High) / s(ErriLevel::Low)
}

struct Row<'a> {
    quantity: String,
    unit: &'a str,
    paper: &'a str,
    paper_value: f64,
    ours: Option<(f64, String)>,
    ours_filtered: Option<f64>,
    causes: Vec<String>,
}

fn finish(r: Row<'_>, reduced: bool) -> Comparison {
    let ratio = r.ours.as_ref().map(|(v, _)| v / r.paper_value);
    let agrees = ratio.is_some_and(|x| (AGREEMENT.0..=AGREEMENT.1).contains(&x));
    let comment = match (&r.ours, ratio) {
        (Some((v, from)), Some(q)) => {
            let verdict = if agrees {
                format!(
                    "ratio {q:.2}, inside the {}–{} band",
                    AGREEMENT.0, AGREEMENT.1
                )
            } else if q < 1.0 {
                format!(
                    "ratio {q:.2}: {:.2} times smaller than the paper's",
                    1.0 / q
                )
            } else {
                format!("ratio {q:.2}: {q:.2} times the paper's")
            };
            let filtered = r
                .ours_filtered
                .map(|f| {
                    format!(
                        " EN 14363-filtered {f:.4} {} (ratio {:.2}).",
                        r.unit,
                        f / r.paper_value
                    )
                })
                .unwrap_or_default();
            let prefix = if reduced {
                "Reduced setup (three-span test bridge, one car, 0.2 s): not comparable with the paper. "
            } else {
                ""
            };
            format!(
                "{prefix}ours {v:.4} {} ({from}) against {} — {verdict}.{filtered} {}",
                r.unit,
                r.paper,
                r.causes.join(" ")
            )
        }
        _ => "not available: the run did not complete or did not record it.".into(),
    };
    Comparison {
        quantity: r.quantity,
        unit: r.unit.into(),
        paper: r.paper.into(),
        paper_value: r.paper_value,
        ours: r.ours.as_ref().map(|x| x.0),
        ours_filtered: r.ours_filtered,
        ours_from: r.ours.map(|x| x.1).unwrap_or_default(),
        ratio,
        agrees,
        comment: comment.trim_end().into(),
        previous: None,
    }
}

/// Our values of an earlier report's table against the paper, by quantity (its `report.json`).
pub fn previous_values(file: &std::path::Path) -> Res<Vec<(String, f64)>> {
    let text = std::fs::read_to_string(file)
        .map_err(|e| format!("--previous {}: cannot read: {e}", file.display()))?;
    let j: serde_json::Value = serde_json::from_str(&text)
        .map_err(|e| format!("--previous {}: not JSON: {e}", file.display()))?;
    let rows = j["paper_comparison"]["rows"].as_array().ok_or_else(|| {
        format!(
            "--previous {}: field paper_comparison.rows missing (not a report.json of viaduct paper)",
            file.display()
        )
    })?;
    Ok(rows
        .iter()
        .filter_map(|r| Some((r["quantity"].as_str()?.to_string(), r["ours"].as_f64()?)))
        .collect())
}

/// The nearest of the named reference frequencies to `f`.
fn nearest(f: f64, refs: &[(String, f64)]) -> Option<&(String, f64)> {
    refs.iter()
        .filter(|(_, r)| r.is_finite() && *r > 0.0)
        .min_by(|a, b| (a.1 / f).ln().abs().total_cmp(&(b.1 / f).ln().abs()))
}

/// The paper's numbers (section 3.2, 350 km/h) against ours.
pub fn comparisons(e: &Evidence<'_>) -> Vec<Comparison> {
    let (records, focus, kmh) = (e.records, e.focus, e.kmh);
    let tag = speed_tag(kmh);
    let from = |id: ScenarioId, at: f64, what: &str| -> String {
        let mut l = format!("{}{what} at {} km/h", id.label(), speed_tag(at));
        if let Some(r) = find(records, &run_key(id, at)).filter(|r| !r.completed) {
            l.push_str(&format!(
                " — INCOMPLETE run, stopped at t = {:.3} s",
                r.t_end_s
            ));
        }
        l
    };
    let best = |ids: &[ScenarioId], q: &str, scale: f64, what: &str| -> Option<(f64, String)> {
        ids.iter()
            .filter_map(|&id| peak(records, id, kmh, q).map(|v| (v * scale, from(id, kmh, what))))
            .reduce(|a, b| if b.0 > a.0 { b } else { a })
    };
    let p = &focus.point;
    let car = focus.car;
    let car_ay = format!("car{car}.ay");
    let car_ay_f = format!("car{car}.ay_filtered");
    let sigma = erri_sigma_ratio();
    let mut rows = Vec::new();

    // Deck lateral displacement.
    let uy = format!("{p}.uy");
    let deck = best(
        &[
            ScenarioId::MovingLoads,
            ScenarioId::Coupled,
            ScenarioId::CoupledIrregular,
        ],
        &uy,
        1e3,
        " (largest of 1, 3a, 3b)",
    );
    let mut c = Vec::new();
    let u1 = peak(records, ScenarioId::MovingLoads, kmh, &uy).map(|v| v * 1e3);
    let u3a = peak(records, ScenarioId::Coupled, kmh, &uy).map(|v| v * 1e3);
    let u3b = peak(records, ScenarioId::CoupledIrregular, kmh, &uy).map(|v| v * 1e3);
    if let (Some(a), Some(b), Some(d)) = (u1, u3a, u3b) {
        let hi = a.max(b).max(d);
        let lo = a.min(b).min(d);
        c.push(format!(
            "Scenarios 1, 3a, 3b give {a:.3}, {b:.3}, {d:.3} mm: the vehicle's dynamics and the \
             irregularities change the deck's peak by {:.1} %, so the gap lies in the bridge's \
             response to the moving axle loads themselves.",
            (hi - lo) / hi * 100.0
        ));
    }
    let slow = e.speeds.iter().copied().fold(f64::NAN, f64::min);
    if let (Some(us), Some(a)) = (
        peak(records, ScenarioId::MovingLoads, slow, &uy).map(|v| v * 1e3),
        u1,
    ) {
        if slow < kmh {
            c.push(format!(
                "With moving loads the peak is {us:.3} mm at {} km/h and {a:.3} mm at {tag} km/h \
                 ({}): the response is nearly quasi-static, no resonance the speed could excite.",
                speed_tag(slow),
                pct(a, us)
            ));
        }
    }
    let st = e.statics;
    if let Some(rail) = best(
        &[
            ScenarioId::MovingLoads,
            ScenarioId::Coupled,
            ScenarioId::CoupledIrregular,
        ],
        &format!("{p}.uy_rail"),
        1e3,
        "",
    ) {
        c.push(format!(
            "The monitor lies on the deck axis (centroid); at rail level, {:.2} m above, \
             uy − h·rx peaks at {:.3} mm (ratio {:.2}).",
            st.rail_head_height_m,
            rail.0,
            rail.0 / 9.0
        ));
    }
    if e.axle_load_n > 0.0 && st.track_offset_m != 0.0 {
        let torque = e.axle_load_n * st.track_offset_m.abs();
        c.push(format!(
            "The lever of the lateral response is the track torque: axle load {:.1} kN × \
             {:.2} m track eccentricity = {:.0} kN·m per axle, which the bearing pair ({:.1} m \
             apart, {:.1} m below the axis) passes to the pier heads as a couple of ±{:.0} kN per \
             axle. How far the deck sways under it at the first lateral frequency {:.3} Hz \
             depends on properties of the bridge that are not public \
             (bridge-fmu/resources/las-piedras.md); the effect of each on this displacement, \
             measured with the frequency held, is tabulated in docs/paper/sensitivity.md \
             (`scenarios/las-piedras/sensitivity/study.py`).",
            e.axle_load_n / 1e3,
            st.track_offset_m.abs(),
            torque / 1e3,
            st.bearing_spacing_m,
            st.bearing_eccentricity_m,
            torque / st.bearing_spacing_m / 1e3,
            st.first_lateral_hz
        ));
    }
    rows.push(Row {
        quantity: format!("max lateral deck displacement at {p} (paper: span 11 midspan)"),
        unit: "mm",
        paper: "9",
        paper_value: 9.0,
        ours: deck,
        ours_filtered: None,
        causes: c,
    });

    // Carbody acceleration with irregularities: the largest of 2a, 2b, 3b (row of earlier
    // reports), then 2a and 3b alone with the side-by-side runs that explain them.
    rows.push(Row {
        quantity: format!("max lateral carbody acceleration, car {car}, with irregularities"),
        unit: "m/s²",
        paper: "0.2–0.3",
        paper_value: 0.25,
        ours: best(
            &[
                ScenarioId::RigidIrregular,
                ScenarioId::VirtualPath,
                ScenarioId::CoupledIrregular,
            ],
            &car_ay,
            1.0,
            " (largest of 2a, 2b, 3b)",
        ),
        ours_filtered: [
            ScenarioId::RigidIrregular,
            ScenarioId::VirtualPath,
            ScenarioId::CoupledIrregular,
        ]
        .iter()
        .filter_map(|&id| peak(records, id, kmh, &car_ay_f))
        .reduce(f64::max),
        causes: vec![],
    });
    for id in [ScenarioId::RigidIrregular, ScenarioId::CoupledIrregular] {
        let mut c = Vec::new();
        let base = peak(records, id, kmh, &car_ay);
        let low = peak_of(records, &format!("{}-low", run_key(id, kmh)), &car_ay);
        if let (Some(h), Some(l)) = (base, low) {
            c.push(format!(
                "The irregularity level sets it: ERRI B176 high {h:.4}, low {l:.4} m/s² (ratio \
                 {:.2}, against the levels' σ ratio {sigma:.2} over 3–25 m); the paper's \
                 \"upper bounds of deviations\" read as the high level.",
                h / l
            ));
        }
        if id == ScenarioId::CoupledIrregular {
            let det = peak_of(records, &format!("{}-ice3", run_key(id, kmh)), &car_ay);
            if let (Some(b), Some(d)) = (base, det) {
                c.push(format!(
                    "With the detailed ICE 3 (car {car} a light car) it is {d:.4} m/s² ({} \
                     against the paper's identical cars).",
                    pct(d, b)
                ));
            }
        }
        if id == ScenarioId::RigidIrregular {
            if let (Some(pk), Some(sw)) = (e.causes.spectrum_2a.first(), e.sway) {
                c.push(format!(
                    "Its spectrum peaks at {:.2} Hz; the carbody's sway modes computed from the \
                     train are {:.2} Hz (lower, lateral with roll) and {:.2} Hz (upper), the \
                     pure lateral mode {:.2} Hz.",
                    pk.frequency_hz, sw.lower_hz, sw.upper_hz, sw.lateral_hz
                ));
            }
        }
        rows.push(Row {
            quantity: format!(
                "max lateral carbody acceleration, car {car}, scenario {}",
                id.label()
            ),
            unit: "m/s²",
            paper: "0.2–0.3",
            paper_value: 0.25,
            ours: base.map(|v| (v, from(id, kmh, ""))),
            ours_filtered: peak(records, id, kmh, &car_ay_f),
            causes: c,
        });
    }

    // The bridge's share: 3a, and the difference reading.
    let mut c = Vec::new();
    let v = kmh / 3.6;
    let mut refs: Vec<(String, f64)> = st
        .modes
        .iter()
        .filter(|m| m.kind == "lateral")
        .map(|m| {
            (
                format!("deck lateral mode {} ({:.3} Hz)", m.index, m.frequency_hz),
                m.frequency_hz,
            )
        })
        .collect();
    if let Some(sw) = e.sway {
        refs.push((
            format!("carbody lower sway ({:.2} Hz)", sw.lower_hz),
            sw.lower_hz,
        ));
        refs.push((
            format!("carbody upper sway ({:.2} Hz)", sw.upper_hz),
            sw.upper_hz,
        ));
    }
    if focus.span_m > 0.0 {
        let f = v / focus.span_m;
        refs.push((format!("span passing v/L ({f:.2} Hz)"), f));
    }
    if !e.causes.spectrum_3a.is_empty() {
        let lines: Vec<String> = e
            .causes
            .spectrum_3a
            .iter()
            .map(|pk| {
                let near = nearest(pk.frequency_hz, &refs)
                    .map(|(name, _)| format!(", nearest {name}"))
                    .unwrap_or_default();
                format!("{:.2} Hz ({:.4} m/s²{near})", pk.frequency_hz, pk.amplitude)
            })
            .collect();
        c.push(format!(
            "Its spectrum (Hann, {:.1} s record, resolution ≈ {:.2} Hz) has its largest lines at {}.",
            e.causes.record_s,
            1.0 / e.causes.record_s.max(1e-9),
            lines.join("; ")
        ));
    }
    if let (Some(sw), Some(first)) = (e.sway, st.modes.iter().find(|m| m.kind == "lateral")) {
        let r = first.frequency_hz / sw.lower_hz;
        // Base-excited 1-DOF, undamped: carbody/track amplitude 1/(1 − r²).
        let gain = 1.0 / (1.0 - r * r).abs();
        let w2 = (2.0 * std::f64::consts::PI * first.frequency_hz).powi(2);
        let ay3a = peak(records, ScenarioId::Coupled, kmh, &car_ay);
        let mut s = format!(
            "The deck's first lateral mode ({:.3} Hz) is {r:.2} of the carbody's lower sway \
             ({:.2} Hz), not far below it (undamped base-excitation gain 1/(1 − r²) = \
             {gain:.2}).",
            first.frequency_hz, sw.lower_hz
        );
        if let (Some(u), Some(a)) = (u3a, ay3a) {
            let harmonic = w2 * u * 1e-3 * gain;
            s.push_str(&format!(
                " Were the track under the car oscillating like the monitor point in that mode \
                 ({u:.3} mm), the carbody would see (2πf)²·u·gain = {harmonic:.4} m/s²; the \
                 measured {a:.4} m/s² is {:.2} of it: the deck's deflection follows the train \
                 nearly statically, so the car rides on a slowly changing offset rather than an \
                 oscillating track.",
                a / harmonic
            ));
        }
        c.push(s);
    }
    if let Some(d) = e.causes.share_difference {
        c.push(format!(
            "The other reading of the paper's share, max |ay_3b(t) − ay_2a(t)| (bridge on against \
             off, same irregularities), is {d:.4} m/s² (ratio {:.2}{}).",
            d / 0.05,
            e.causes
                .share_difference_filtered
                .map(|f| format!("; 0.4–10 Hz filtered {f:.4}, ratio {:.2}", f / 0.05))
                .unwrap_or_default()
        ));
    }
    rows.push(Row {
        quantity: format!("lateral carbody acceleration from the bridge's deformation, car {car}"),
        unit: "m/s²",
        paper: "≈ 0.05",
        paper_value: 0.05,
        ours: peak(records, ScenarioId::Coupled, kmh, &car_ay)
            .map(|v| (v, from(ScenarioId::Coupled, kmh, ""))),
        ours_filtered: peak(records, ScenarioId::Coupled, kmh, &car_ay_f),
        causes: c,
    });

    // Wheel force, the paper's figure 12 wheel, at each speed (the paper shows 350 km/h).
    let wk = focus.wheelset;
    let wq = format!("wheelset{wk}.Y_left");
    let wq_f = format!("wheelset{wk}.Y_left_filtered");
    let mut speeds: Vec<f64> = e.speeds.to_vec();
    speeds.sort_by(f64::total_cmp);
    for &at in &speeds {
        let mut c = Vec::new();
        if at != kmh {
            c.push("The paper shows 350 km/h only; its ≈ 15 kN is the bound at the speed of the greatest effects.".into());
        }
        let base = peak(records, ScenarioId::CoupledIrregular, at, &wq);
        let low = peak_of(
            records,
            &format!("{}-low", run_key(ScenarioId::CoupledIrregular, at)),
            &wq,
        );
        if let (Some(h), Some(l)) = (base, low) {
            c.push(format!(
                "ERRI B176 high {:.2} kN, low {:.2} kN (ratio {:.2}, σ ratio {sigma:.2}).",
                h / 1e3,
                l / 1e3,
                h / l
            ));
        }
        let det = peak_of(
            records,
            &format!("{}-ice3", run_key(ScenarioId::CoupledIrregular, at)),
            &wq,
        );
        if let (Some(b), Some(d)) = (base, det) {
            c.push(format!(
                "Detailed ICE 3: {:.2} kN ({}).",
                d / 1e3,
                pct(d, b)
            ));
        }
        c.extend(flange_root_sentences(e, at));
        let any = peak(records, ScenarioId::CoupledIrregular, at, "wheels.Y_max");
        if let Some(a) = any {
            c.push(format!("Largest over all wheels {:.2} kN.", a / 1e3));
        }
        rows.push(Row {
            quantity: if at == kmh {
                "lateral force of one wheel".into()
            } else {
                format!("lateral force of one wheel at {} km/h", speed_tag(at))
            },
            unit: "kN",
            paper: "≈ 15",
            paper_value: PAPER_WHEEL_Y_KN,
            ours: base.map(|v| {
                (
                    v / 1e3,
                    from(
                        ScenarioId::CoupledIrregular,
                        at,
                        &format!(", wheelset {wk} left wheel"),
                    ),
                )
            }),
            ours_filtered: peak(records, ScenarioId::CoupledIrregular, at, &wq_f).map(|v| v / 1e3),
            causes: c,
        });
    }
    rows.push(Row {
        quantity: "lateral force of any wheel (largest)".into(),
        unit: "kN",
        paper: "≈ 15",
        paper_value: PAPER_WHEEL_Y_KN,
        ours: best(
            &[ScenarioId::CoupledIrregular],
            "wheels.Y_max",
            1e-3,
            ", largest over all wheels",
        ),
        ours_filtered: peak(
            records,
            ScenarioId::CoupledIrregular,
            kmh,
            "wheels.Y_max_filtered",
        )
        .map(|v| v / 1e3),
        causes: {
            let mut c = vec![
                "The paper plots one wheel; the largest over 64 wheels is the upper envelope."
                    .into(),
            ];
            let tread = peak(
                records,
                ScenarioId::CoupledIrregular,
                kmh,
                "wheels.Y_max_tread",
            );
            if let (Some(t), Some(j)) = (tread, &focus.flange_root) {
                c.push(format!(
                    "With every wheel on its tread (|Δy| below the flange-root jump at {:.2} mm) \
                     the largest is {:.2} kN (ratio {:.2}).",
                    j.dy_m() * 1e3,
                    t / 1e3,
                    t / (PAPER_WHEEL_Y_KN * 1e3)
                ));
            }
            c
        },
    });
    rows.into_iter().map(|r| finish(r, e.reduced)).collect()
}

/// Where the focus wheelset ran when its left wheel's lateral force peaked in 3b at `at` km/h:
/// its shift against the flange-root jump of the wheel/rail pair, what the jump does to the normal
/// force's lateral share Q·tan γ at the static wheel load, and the peak with the contact on the
/// tread. Empty when the run has no Δy monitor or the pair has no jump.
fn flange_root_sentences(e: &Evidence<'_>, at: f64) -> Vec<String> {
    let wk = e.focus.wheelset;
    let get = |q: &str| peak(e.records, ScenarioId::CoupledIrregular, at, q);
    let (Some(j), Some(dy), Some(tread)) = (
        e.focus.flange_root.as_ref(),
        get(&format!("wheelset{wk}.dy_at_Y_left_peak")),
        get(&format!("wheelset{wk}.Y_left_tread")),
    ) else {
        return Vec::new();
    };
    let root = j.dy_m();
    let q0 = 0.5 * e.axle_load_n;
    let mut c = vec![format!(
        "At that peak wheelset {wk} is shifted Δy = {:.2} mm toward the left rail, {} the jump of \
         the left wheel's contact point from the tread to the flange root at {:.2} mm (contact \
         angle {:.3} → {:.3} rad: the normal force's lateral share Q·tan γ at the static wheel \
         load {:.1} kN goes from {:.1} to {:.1} kN).",
        dy * 1e3,
        if dy >= root { "past" } else { "short of" },
        root * 1e3,
        j.gamma_before_rad,
        j.gamma_after_rad,
        q0 / 1e3,
        q0 * j.gamma_before_rad.tan() / 1e3,
        q0 * j.gamma_after_rad.tan() / 1e3,
    )];
    let on_root = get(&format!("wheelset{wk}.flange_root_s"))
        .map(|t| format!("; the wheel runs on its flange root for {t:.3} s of the run"))
        .unwrap_or_default();
    c.push(format!(
        "With the left contact on the tread (Δy < {:.2} mm) its peak is {:.2} kN (ratio {:.2}){on_root}.",
        root * 1e3,
        tread / 1e3,
        tread / (PAPER_WHEEL_Y_KN * 1e3)
    ));
    c
}

#[cfg(test)]
mod tests {
    use super::super::super::analysis::RunNumbers;
    use super::super::super::statics::ModeRow;
    use super::*;
    use vehicle_fmu::contact::flange_root::ContactJump;

    fn record(key: &str, peaks: &[(&str, f64)]) -> RunRecord {
        let mut numbers = RunNumbers::default();
        for (k, v) in peaks {
            numbers.peaks.insert((*k).into(), *v);
        }
        RunRecord {
            key: key.into(),
            scenario: key.split('-').next().unwrap().into(),
            description: String::new(),
            speed_kmh: 350.0,
            dir: String::new(),
            completed: true,
            error: None,
            wall_s: 0.0,
            t_end_s: 0.0,
            steps: 0,
            iterations_mean: 0.0,
            numbers,
        }
    }

    fn statics() -> Statics {
        Statics {
            bridge: "b".into(),
            config_origin: "test".into(),
            rail_head_height_m: 2.55,
            track_offset_m: 2.35,
            bearing_spacing_m: 6.0,
            bearing_eccentricity_m: 2.8,
            modes: vec![ModeRow {
                index: 1,
                frequency_hz: 0.313,
                kind: "lateral".into(),
            }],
            first_lateral_hz: 0.313,
            span_m: 63.5,
            checks: vec![],
            irregularity_file: None,
            irregularity: None,
            irregularity_fit: None,
            notes: vec![],
        }
    }

    fn table(deck_m: f64, ay_3a: f64) -> Vec<Comparison> {
        let records = vec![
            record("1-350", &[("span11_mid.uy", deck_m * 0.98)]),
            record(
                "3a-350",
                &[("span11_mid.uy", deck_m * 0.99), ("car4.ay", ay_3a)],
            ),
            record(
                "3b-350",
                &[
                    ("span11_mid.uy", deck_m),
                    ("car4.ay", 0.2),
                    ("wheelset13.Y_left", 14e3),
                ],
            ),
            record("2a-350", &[("car4.ay", 0.21)]),
            record("2a-350-low", &[("car4.ay", 0.12)]),
        ];
        with_evidence(&records, None, comparisons)
    }

    /// The Las Piedras focus (span 11, car 4, wheelset 13) with `flange_root`, and the evidence of
    /// `records` at 350 km/h handed to `f`.
    fn with_evidence<R>(
        records: &[RunRecord],
        flange_root: Option<ContactJump>,
        f: impl FnOnce(&Evidence<'_>) -> R,
    ) -> R {
        let focus = Focus {
            point: "span11_mid".into(),
            span_m: 63.5,
            rail_height_m: 2.55,
            car: 4,
            wheelset: 13,
            flange_root,
        };
        let st = statics();
        let causes = Causes::default();
        f(&Evidence {
            records,
            focus: &focus,
            kmh: 350.0,
            speeds: &[350.0],
            reduced: false,
            statics: &st,
            causes: &causes,
            sway: None,
            axle_load_n: 152_055.0,
        })
    }

    #[test]
    fn the_table_pins_the_papers_values_and_its_band() {
        // The paper (section 3.2 at 350 km/h): deck 9 mm; carbody 0.2–0.3 m/s² with
        // irregularities; ≈ 0.05 m/s² from the bridge; ≈ 15 kN on one wheel.
        let t = table(9e-3 * 0.63, 0.007);
        let row = |q: &str| t.iter().find(|c| c.quantity.starts_with(q)).unwrap();
        let deck = row("max lateral deck displacement");
        assert_eq!(deck.paper_value, 9.0);
        assert!((deck.ratio.unwrap() - 0.63).abs() < 1e-12 && !deck.agrees);
        assert_eq!(
            row("max lateral carbody acceleration, car 4, scenario 3b").paper_value,
            0.25
        );
        assert_eq!(
            row("lateral carbody acceleration from the bridge").paper_value,
            0.05
        );
        let wheel = row("lateral force of one wheel");
        assert_eq!(wheel.paper_value, 15.0);
        // 14/15 = 0.93: inside 0.8–1.25.
        assert!(wheel.agrees && (wheel.ratio.unwrap() - 14.0 / 15.0).abs() < 1e-12);
        let a2 = row("max lateral carbody acceleration, car 4, scenario 2a");
        assert!(
            a2.comment.contains("high 0.2100, low 0.1200"),
            "{}",
            a2.comment
        );
        // The band is symmetric in ratio.
        assert!((AGREEMENT.0 * AGREEMENT.1 - 1.0).abs() < 1e-12);
    }

    #[test]
    fn sentences_follow_the_numbers() {
        let a = table(5.7e-3, 0.007);
        let b = table(8.1e-3, 0.04);
        for (x, y) in a.iter().zip(&b) {
            if x.ours != y.ours {
                assert_ne!(x.comment, y.comment, "{}", x.quantity);
            }
        }
        let deck = |t: &[Comparison]| t[0].comment.clone();
        assert!(deck(&a).contains("5.7000 mm") && deck(&b).contains("8.1000 mm"));
        // The torque sentence is computed: 152.055 kN × 2.35 m = 357 kN·m, ±60 kN over 6 m.
        assert!(
            deck(&a).contains("357 kN·m") && deck(&a).contains("±60 kN"),
            "{}",
            deck(&a)
        );
        assert!(b[0].agrees && !a[0].agrees);
    }

    #[test]
    fn the_wheel_force_sentence_says_on_which_side_of_the_flange_root_the_peak_was() {
        let at = |dy: f64, tread: f64| {
            let records = vec![record(
                "3b-350",
                &[
                    ("wheelset13.Y_left", 25.6e3),
                    ("wheelset13.dy_at_Y_left_peak", dy),
                    ("wheelset13.Y_left_tread", tread),
                    ("wheelset13.flange_root_s", 0.223),
                ],
            )];
            let jump = ContactJump {
                dy_before_m: 4.86e-3,
                dy_after_m: 4.88e-3,
                gamma_before_rad: 0.125,
                gamma_after_rad: 0.30,
                jump_m: 0.011,
            };
            with_evidence(&records, Some(jump), |e| {
                flange_root_sentences(e, 350.0).join(" ")
            })
        };
        let past = at(5.85e-3, 7.3e3);
        // Q0 = 76.03 kN: Q0 tan 0.125 = 9.55 kN, Q0 tan 0.30 = 23.52 kN; 7.3/15 = 0.49.
        for s in [
            "Δy = 5.85 mm",
            "past the jump",
            "at 4.87 mm",
            "from 9.6 to 23.5 kN",
            "7.30 kN (ratio 0.49)",
            "0.223 s",
        ] {
            assert!(past.contains(s), "{s:?} not in {past}");
        }
        let short = at(3.0e-3, 25.6e3);
        assert!(short.contains("short of the jump") && short.contains("25.60 kN (ratio 1.71)"));
    }

    #[test]
    fn erri_levels_sigma_ratio_is_the_square_root_of_the_coefficients() {
        assert!((erri_sigma_ratio() - (6.125e-7f64 / 2.119e-7).sqrt()).abs() < 1e-12);
    }
}
