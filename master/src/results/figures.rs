//! Figures of a run, drawn from `timeseries.csv` after it is complete: deck displacements at the
//! monitor points (lateral, vertical), carbody lateral accelerations, wheel lateral forces of the
//! first car; for other couplings, the first monitors. Each is written as SVG and PNG
//! ([`super::chart`]): titled, with time and value axes in their units and a legend.

use std::path::Path;

use serde::Serialize;

use super::chart::{Chart, Line, Panel};

/// What one figure shows.
#[derive(Clone, Debug, Serialize, serde::Deserialize)]
pub struct FigureInfo {
    /// The PNG (quick look).
    pub file: String,
    /// The same figure as SVG (text as text, for reports).
    pub svg: String,
    pub title: String,
    /// Value axis: quantity and unit.
    pub y_axis: String,
    /// Signals (CSV columns) in legend order.
    pub signals: Vec<String>,
    /// Time axis, s.
    pub t_range: [f64; 2],
    /// Value axis as drawn, in the axis unit.
    pub y_range: [f64; 2],
}

impl FigureInfo {
    /// The files written for this figure.
    pub fn files(&self) -> [String; 2] {
        [self.file.clone(), self.svg.clone()]
    }
}

const MAX_SIGNALS: usize = 8;

fn is_bridge_point(col: &str, q: &str) -> bool {
    let Some((_, rest)) = col.split_once(".monitor.") else {
        return false;
    };
    rest.ends_with(&format!(".{q}")) && !rest.starts_with("car") && !rest.starts_with("wheelset[")
}

/// Legend label of a column: what follows `.monitor.`, without the quantity suffix when the
/// figure is of one quantity.
fn label(col: &str, suffix: Option<&str>) -> String {
    let name = col.split_once(".monitor.").map_or(col, |(_, r)| r);
    match suffix {
        Some(q) => name
            .strip_suffix(&format!(".{q}"))
            .unwrap_or(name)
            .to_string(),
        None => name.to_string(),
    }
}

/// One figure of the run: file stem, title, value axis, scale from SI to the axis unit, the
/// quantity suffix shared by its columns, and the columns.
struct Group {
    stem: &'static str,
    title: &'static str,
    y_axis: &'static str,
    scale: f64,
    suffix: Option<&'static str>,
    cols: Vec<usize>,
}

/// Read `timeseries.csv` in `dir` and write the figures there.
pub fn write_figures(dir: &Path) -> std::io::Result<Vec<FigureInfo>> {
    let path = dir.join("timeseries.csv");
    if std::fs::metadata(&path)?.len() == 0 {
        return Ok(Vec::new());
    }
    let mut table = super::table::CsvTable::open(&path, false)?;
    let names = std::mem::take(&mut table.header);
    let cols: Vec<&str> = names.iter().map(String::as_str).collect();
    let pick = |f: &dyn Fn(&str) -> bool| -> Vec<usize> {
        (1..cols.len())
            .filter(|&i| f(cols[i]))
            .take(MAX_SIGNALS)
            .collect()
    };
    let first_car_wheel = |c: &str| {
        ["1", "2", "3", "4"].iter().any(|k| {
            c.ends_with(&format!(".monitor.wheelset[{k}].Y_left"))
                || c.ends_with(&format!(".monitor.wheelset[{k}].Y_right"))
        })
    };
    let mut groups = vec![
        Group {
            stem: "deck_uy",
            title: "Lateral deck displacement at the monitor points",
            y_axis: "lateral displacement uy, mm",
            scale: 1e3,
            suffix: Some("uy"),
            cols: pick(&|c| is_bridge_point(c, "uy")),
        },
        Group {
            stem: "deck_uz",
            title: "Vertical deck displacement at the monitor points",
            y_axis: "vertical displacement uz, mm",
            scale: 1e3,
            suffix: Some("uz"),
            cols: pick(&|c| is_bridge_point(c, "uz")),
        },
        Group {
            stem: "carbody_ay",
            title: "Lateral carbody acceleration",
            y_axis: "lateral acceleration ay, m/s²",
            scale: 1.0,
            suffix: Some("ay"),
            cols: pick(&|c| c.contains(".monitor.car") && c.ends_with(".ay")),
        },
        Group {
            stem: "wheel_Y",
            title: "Lateral wheel forces of the first car",
            y_axis: "lateral wheel force Y, kN",
            scale: 1e-3,
            suffix: None,
            cols: pick(&first_car_wheel),
        },
    ];
    groups.retain(|g| !g.cols.is_empty());
    if groups.is_empty() {
        groups.push(Group {
            stem: "monitors",
            title: "Monitored outputs",
            y_axis: "value, SI units of each output",
            scale: 1.0,
            suffix: None,
            cols: (1..cols.len()).take(MAX_SIGNALS).collect(),
        });
    }
    // Only the time and the plotted columns are parsed (a run writes ≈ 300 columns).
    let mut data: Vec<Vec<f64>> = vec![Vec::new(); cols.len()];
    let mut wanted: Vec<usize> = std::iter::once(0)
        .chain(groups.iter().flat_map(|g| g.cols.iter().copied()))
        .collect();
    wanted.sort_unstable();
    wanted.dedup();
    let mut rec = ::csv::StringRecord::new();
    while table.next_record(&mut rec)? {
        for &i in &wanted {
            data[i].push(rec.get(i).and_then(|v| v.parse().ok()).unwrap_or(f64::NAN));
        }
    }
    if data[0].len() < 2 {
        return Ok(Vec::new());
    }
    // The figures are independent: each drawn on a thread of its own (here if none can be
    // started), collected in their order.
    let draw = |g: &Group| -> std::io::Result<FigureInfo> {
        let lines = g
            .cols
            .iter()
            .map(|&i| {
                Line::new(
                    label(cols[i], g.suffix),
                    data[0].clone(),
                    data[i].iter().map(|v| v * g.scale).collect(),
                )
            })
            .collect();
        let chart = Chart::new(
            g.title,
            vec![Panel {
                x_label: "time t, s".into(),
                y_label: g.y_axis.into(),
                lines,
                ..Panel::default()
            }],
        );
        let (_, _, ranges) = chart.write(dir, g.stem)?;
        let r = ranges[0];
        Ok(FigureInfo {
            file: format!("{}.png", g.stem),
            svg: format!("{}.svg", g.stem),
            title: g.title.into(),
            y_axis: g.y_axis.into(),
            signals: g.cols.iter().map(|&i| cols[i].to_string()).collect(),
            t_range: [r.0, r.1],
            y_range: [r.2, r.3],
        })
    };
    let drawn: Vec<std::io::Result<FigureInfo>> = std::thread::scope(|s| {
        let handles: Vec<_> = groups
            .iter()
            .map(|g| std::thread::Builder::new().spawn_scoped(s, || draw(g)))
            .collect();
        handles
            .into_iter()
            .zip(&groups)
            .map(|(h, g)| match h {
                Ok(h) => h
                    .join()
                    .unwrap_or_else(|_| Err(std::io::Error::other("drawing a figure panicked"))),
                Err(_) => draw(g),
            })
            .collect()
    });
    let out = drawn.into_iter().collect::<std::io::Result<Vec<_>>>()?;
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn legend_labels_drop_the_participant_and_the_shared_quantity() {
        assert_eq!(
            label("bridge.monitor.span2_mid.uy", Some("uy")),
            "span2_mid"
        );
        assert_eq!(
            label("vehicle.monitor.wheelset[1].Y_left", None),
            "wheelset[1].Y_left"
        );
        assert_eq!(label("t", None), "t");
    }
}
