//! The report's PNG figures (the pictures carry no text: `png` draws no fonts). Each figure is
//! described in report.json/report.md: its signals in colour order and the axes' ranges.

use std::path::Path;

use serde::Serialize;

use super::series::interp;
use crate::results::Plot;

/// Colour names of the plot palette, in order (crate::results::png).
pub const COLOURS: [&str; 8] = [
    "blue", "red", "green", "orange", "purple", "brown", "pink", "cyan",
];

/// What one PNG shows.
#[derive(Clone, Debug, Serialize)]
pub struct Figure {
    pub file: String,
    pub title: String,
    /// Horizontal axis: quantity and unit, and range.
    pub x_axis: String,
    pub x_range: [f64; 2],
    /// Vertical axis: quantity and unit, and range.
    pub y_axis: String,
    pub y_range: [f64; 2],
    /// "label (colour)" per signal.
    pub signals: Vec<String>,
}

/// One curve: label, abscissae, ordinates.
pub struct Curve<'a> {
    pub label: String,
    pub x: &'a [f64],
    pub y: Vec<f64>,
}

/// Draw curves on a common abscissa: the densest curve's, the others interpolated linearly.
pub fn draw(
    dir: &Path,
    file: &str,
    title: &str,
    x_axis: &str,
    y_axis: &str,
    curves: &[Curve],
) -> std::io::Result<Option<Figure>> {
    let Some(base) = curves.iter().max_by_key(|c| c.x.len()) else {
        return Ok(None);
    };
    if base.x.len() < 2 {
        return Ok(None);
    }
    let x = base.x;
    let resampled: Vec<Vec<f64>> = curves
        .iter()
        .map(|c| {
            if std::ptr::eq(c.x, x) {
                c.y.clone()
            } else {
                x.iter()
                    .map(|&xi| {
                        if c.x.is_empty() || xi < c.x[0] || xi > c.x[c.x.len() - 1] {
                            f64::NAN
                        } else {
                            interp(c.x, &c.y, xi)
                        }
                    })
                    .collect()
            }
        })
        .collect();
    let plot = Plot {
        width: 900,
        height: 420,
        t: x,
        series: resampled.iter().map(|v| v.as_slice()).collect(),
    };
    let (x0, x1, lo, hi) = plot.write(&dir.join(file))?;
    Ok(Some(Figure {
        file: file.into(),
        title: title.into(),
        x_axis: x_axis.into(),
        x_range: [x0, x1],
        y_axis: y_axis.into(),
        y_range: [lo, hi],
        signals: curves
            .iter()
            .enumerate()
            .map(|(i, c)| format!("{} ({})", c.label, COLOURS[i % COLOURS.len()]))
            .collect(),
    }))
}
