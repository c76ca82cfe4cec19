//! A run's `timeseries.csv` read back as columns (time first), for the checks and figures.

use std::path::Path;

use crate::results::table::CsvTable;

/// Columns of a time series by name (`component.variable`).
pub struct Series {
    pub t: Vec<f64>,
    names: Vec<String>,
    cols: Vec<Vec<f64>>,
}

impl Series {
    /// Read `path`; keep only the columns for which `keep(name)` is true.
    pub fn read(path: &Path, keep: &dyn Fn(&str) -> bool) -> Result<Series, String> {
        let cannot = |e: std::io::Error| format!("{}: cannot read: {e}", path.display());
        let mut table = CsvTable::open(path, false).map_err(cannot)?;
        let all = std::mem::take(&mut table.header);
        if all.first().map(String::as_str) != Some("time") {
            return Err(format!("{}: first column is not `time`", path.display()));
        }
        let picked: Vec<usize> = (1..all.len()).filter(|&i| keep(&all[i])).collect();
        let mut t = Vec::new();
        let mut cols = vec![Vec::new(); picked.len()];
        let mut f = ::csv::StringRecord::new();
        while table.next_record(&mut f).map_err(cannot)? {
            if f.len() != all.len() {
                // A run stopped mid-row: keep what is complete.
                break;
            }
            let num = |i: usize| {
                f[i].parse::<f64>().map_err(|_| {
                    format!(
                        "{}: line {}, column {}: not a number: {:?}",
                        path.display(),
                        table.line_of(&f),
                        all[i],
                        &f[i]
                    )
                })
            };
            t.push(num(0)?);
            for (c, &i) in cols.iter_mut().zip(&picked) {
                c.push(num(i)?);
            }
        }
        Ok(Series {
            t,
            names: picked.iter().map(|&i| all[i].clone()).collect(),
            cols,
        })
    }

    /// A series from columns in memory: time, then (name, values) of equal length.
    pub fn from_columns(t: Vec<f64>, columns: Vec<(String, Vec<f64>)>) -> Series {
        let (names, cols) = columns.into_iter().unzip();
        Series { t, names, cols }
    }

    /// The column whose name ends with `suffix` (first match).
    pub fn ending(&self, suffix: &str) -> Option<&[f64]> {
        self.names
            .iter()
            .position(|n| n.ends_with(suffix))
            .map(|i| self.cols[i].as_slice())
    }

    /// All columns whose names satisfy `f`, with their names.
    pub fn matching<'a>(&'a self, f: &dyn Fn(&str) -> bool) -> Vec<(&'a str, &'a [f64])> {
        self.names
            .iter()
            .zip(&self.cols)
            .filter(|(n, _)| f(n))
            .map(|(n, c)| (n.as_str(), c.as_slice()))
            .collect()
    }
}

/// Largest |value| (NaN propagates as NaN).
pub fn max_abs(v: &[f64]) -> f64 {
    v.iter().fold(0.0f64, |m, x| {
        if x.is_nan() || m.is_nan() {
            f64::NAN
        } else {
            m.max(x.abs())
        }
    })
}

/// Linear interpolation of (t, y) at `x` (clamped at the ends).
pub fn interp(t: &[f64], y: &[f64], x: f64) -> f64 {
    if t.is_empty() {
        return f64::NAN;
    }
    let j = t.partition_point(|&ti| ti <= x);
    if j == 0 {
        return y[0];
    }
    if j >= t.len() {
        return y[t.len() - 1];
    }
    let (t0, t1) = (t[j - 1], t[j]);
    y[j - 1] + (y[j] - y[j - 1]) * (x - t0) / (t1 - t0)
}
