//! Sliding (moving) mean over a fixed window, as EN 14363 prescribes for the track-shift force
//! and the derailment quotient: the mean over 2 m of track, i.e. over 2/v seconds at speed v.
//!
//! The signal is taken as the linear interpolant of its samples (uneven spacing allowed); the
//! mean over the centred window [t − W/2, t + W/2] is its exact integral divided by W, from a
//! running trapezoidal integral (O(n), no allocation beyond the output). Only windows that lie
//! wholly inside the record are evaluated.

/// Integral of the linear interpolant from t[0] to `x`, with `c[j]` = integral up to t[j] and
/// `j` the index with t[j] ≤ x ≤ t[j+1].
fn integral_at(t: &[f64], y: &[f64], c: &[f64], j: usize, x: f64) -> f64 {
    if j + 1 >= t.len() {
        return c[t.len() - 1];
    }
    let h = t[j + 1] - t[j];
    let tau = x - t[j];
    // ∫₀^τ (y_j + (y_{j+1} − y_j) s/h) ds
    c[j] + y[j] * tau + (y[j + 1] - y[j]) * tau * tau / (2.0 * h)
}

/// Sliding means of `y(t)` over a window of `window` (same unit as `t`), at every sample whose
/// centred window fits inside [t₀, t_end]: pairs (t_i, mean_i). Empty when the record is shorter
/// than the window, or the input is not usable (lengths differ, t not increasing, window ≤ 0).
pub fn sliding_mean(t: &[f64], y: &[f64], window: f64) -> Vec<(f64, f64)> {
    let n = t.len();
    if n < 2 || y.len() != n || !(window > 0.0 && window.is_finite()) {
        return Vec::new();
    }
    if t.windows(2)
        .any(|w| w[1].partial_cmp(&w[0]) != Some(std::cmp::Ordering::Greater))
    {
        return Vec::new();
    }
    let mut c = vec![0.0; n];
    for j in 1..n {
        c[j] = c[j - 1] + 0.5 * (y[j] + y[j - 1]) * (t[j] - t[j - 1]);
    }
    let half = 0.5 * window;
    let (t0, t1) = (t[0], t[n - 1]);
    let mut out = Vec::new();
    let (mut jl, mut jr) = (0usize, 0usize);
    for i in 0..n {
        let (a, b) = (t[i] - half, t[i] + half);
        if a < t0 || b > t1 {
            continue;
        }
        while jl + 1 < n - 1 && t[jl + 1] <= a {
            jl += 1;
        }
        while jr + 1 < n - 1 && t[jr + 1] <= b {
            jr += 1;
        }
        let m = (integral_at(t, y, &c, jr, b) - integral_at(t, y, &c, jl, a)) / window;
        out.push((t[i], m));
    }
    out
}

/// Largest |sliding mean| and the time it occurs; `None` when no window fits.
pub fn max_abs_sliding_mean(t: &[f64], y: &[f64], window: f64) -> Option<(f64, f64)> {
    sliding_mean(t, y, window)
        .into_iter()
        .map(|(t, m)| (t, m.abs()))
        .fold(None, |best, (t, m)| match best {
            Some((_, b)) if b >= m => best,
            _ => Some((t, m)),
        })
}

/// Window in seconds for a distance `length_m` of track at speed `speed_m_s` (2 m → 2/v).
pub fn window_for_distance(length_m: f64, speed_m_s: f64) -> f64 {
    length_m / speed_m_s
}

#[cfg(test)]
mod tests {
    use super::*;

    fn grid(n: usize, dt: f64) -> Vec<f64> {
        (0..n).map(|i| i as f64 * dt).collect()
    }

    #[test]
    fn mean_of_a_linear_signal_is_its_value_at_the_centre() {
        // ∫ over a window centred at t of (a + b s) ds / W = a + b t, exactly.
        let t = grid(201, 0.01);
        let y: Vec<f64> = t.iter().map(|t| 3.0 - 2.0 * t).collect();
        let m = sliding_mean(&t, &y, 0.1);
        // Windows fit from t = 0.05 to 1.95: 191 samples.
        assert_eq!(m.len(), 191);
        for (ti, mi) in m {
            assert!((mi - (3.0 - 2.0 * ti)).abs() < 1e-12, "{ti} {mi}");
        }
    }

    #[test]
    fn mean_of_a_sine_has_the_sinc_factor() {
        // (1/W) ∫ sin(ω s) ds over [t − W/2, t + W/2] = sin(ω t) · sin(ωW/2)/(ωW/2).
        let (omega, w) = (2.0 * std::f64::consts::PI * 5.0, 0.06);
        let t = grid(20001, 1e-4);
        let y: Vec<f64> = t.iter().map(|t| (omega * t).sin()).collect();
        let factor = (omega * w / 2.0).sin() / (omega * w / 2.0);
        let (_, peak) = max_abs_sliding_mean(&t, &y, w).unwrap();
        // Trapezoid error ~ (ω h)²/12 ≈ 8e-6 relative.
        assert!((peak - factor).abs() < 1e-4, "{peak} vs {factor}");
    }

    #[test]
    fn a_short_pulse_is_spread_over_the_window() {
        // A 0.5 m rectangular pulse of height 60 kN seen through the 2 m window at 50 m/s:
        // the sliding mean peaks at 60 · 0.5 / 2 = 15 kN. Sampled finely with sharp edges.
        let v = 50.0;
        let t = grid(40001, 2.5e-6);
        let y: Vec<f64> = t
            .iter()
            .map(|&t| {
                let x = v * t;
                if (2.0..2.5).contains(&x) {
                    60e3
                } else {
                    0.0
                }
            })
            .collect();
        let w = window_for_distance(2.0, v);
        assert!((w - 0.04).abs() < 1e-15);
        let (_, peak) = max_abs_sliding_mean(&t, &y, w).unwrap();
        assert!((peak - 15e3).abs() < 15e3 * 1e-3, "{peak}");
    }

    #[test]
    fn uneven_spacing_is_integrated_exactly() {
        // Piecewise linear data: y = t² sampled unevenly; the interpolant's integral over
        // [0.5, 1.5] by hand: samples at 0, 0.5, 1, 1.5, 2 (even) plus 0.7 (uneven).
        let t = [0.0, 0.5, 0.7, 1.0, 1.5, 2.0];
        let y: Vec<f64> = t.iter().map(|t| t * t).collect();
        let m = sliding_mean(&t, &y, 1.0);
        let at1 = m.iter().find(|(ti, _)| *ti == 1.0).unwrap().1;
        // Trapezoids on [0.5,0.7], [0.7,1], [1,1.5]: 0.2·(0.25+0.49)/2 + 0.3·(0.49+1)/2
        // + 0.5·(1+2.25)/2.
        let exact = 0.2 * 0.74 / 2.0 + 0.3 * 1.49 / 2.0 + 0.5 * 3.25 / 2.0;
        assert!((at1 - exact).abs() < 1e-12, "{at1} vs {exact}");
    }

    #[test]
    fn records_shorter_than_the_window_give_nothing() {
        let t = grid(11, 0.01);
        let y = vec![1.0; 11];
        assert!(sliding_mean(&t, &y, 0.5).is_empty());
        assert!(max_abs_sliding_mean(&t, &y, 0.5).is_none());
        assert!(sliding_mean(&t, &y[..5], 0.01).is_empty());
    }
}
