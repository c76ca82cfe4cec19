//! Log–log plots for convergence studies (error against macro step, residual against
//! iteration), drawn with the text-free [`super::png::Plot`]: both axes are log10 of the
//! values; a missing or non-positive value breaks its line. What the axes span goes to the
//! caller's description of the figure.

use std::path::Path;

use super::png::Plot;

/// log10 of positive finite values, NaN otherwise.
fn log10(v: f64) -> f64 {
    if v > 0.0 && v.is_finite() {
        v.log10()
    } else {
        f64::NAN
    }
}

/// Write a log–log plot of `series` (each sampled at `x`, by position). `log_x = false` keeps
/// x linear (residual against iteration). Returns (x_min, x_max, log10 y_min, log10 y_max).
pub fn write(
    path: &Path,
    x: &[f64],
    series: &[Vec<f64>],
    log_x: bool,
) -> std::io::Result<(f64, f64, f64, f64)> {
    let xs: Vec<f64> = x
        .iter()
        .map(|&v| if log_x { log10(v) } else { v })
        .collect();
    let ys: Vec<Vec<f64>> = series
        .iter()
        .map(|s| s.iter().map(|&v| log10(v)).collect())
        .collect();
    let plot = Plot {
        width: 720,
        height: 540,
        t: &xs,
        series: ys.iter().map(Vec::as_slice).collect(),
    };
    plot.write(path)
}
