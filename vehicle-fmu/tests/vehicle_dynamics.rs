//! Verification of the train multibody against closed-form and independent references
//! (`docs/contact.md`, `vehicle-fmu/resources/ice3.md`). Each test states its reference.

use nalgebra::DMatrix;
use vehicle_fmu::contact::conicity::equivalent_conicity;
use vehicle_fmu::contact::{NormalLaw, TangentialMethod};
use vehicle_fmu::multibody::layout::{body, wheelset, CARBODY, CAR_DOFS, WHEELSETS};
use vehicle_fmu::multibody::modal::natural_modes;
use vehicle_fmu::multibody::CarVector;
use vehicle_fmu::train::{CarRef, CarType, TrainConfig};
use vehicle_fmu::vehicle::{
    static_wheel_load, TrackKinematics, Train, VehicleError, VehicleSettings,
};

/// The ICE 3 description reduced to one car of type `intermediate`, modified by `edit`.
fn one_car(edit: impl Fn(&mut CarType)) -> TrainConfig {
    let mut cfg = TrainConfig::ice3();
    cfg.cars = vec![CarRef {
        name: "car1".into(),
        car_type: "intermediate".into(),
    }];
    for t in cfg.car_types.iter_mut() {
        edit(t);
    }
    cfg
}

fn settings(speed: f64, method: TangentialMethod, h: f64) -> VehicleSettings {
    VehicleSettings {
        speed,
        method,
        max_internal_step: h,
        ..VehicleSettings::default()
    }
}

/// Times of the sign changes of a sampled signal (linear interpolation between samples).
fn zero_crossings(t: &[f64], s: &[f64]) -> Vec<f64> {
    let mut out = Vec::new();
    for i in 1..s.len() {
        if (s[i - 1] < 0.0) != (s[i] < 0.0) && s[i] != s[i - 1] {
            out.push(t[i - 1] + (t[i] - t[i - 1]) * s[i - 1] / (s[i - 1] - s[i]));
        }
    }
    out
}

/// Mean frequency from the half-periods between successive zero crossings, Hz.
fn frequency_from_crossings(c: &[f64]) -> f64 {
    let n = c.len() - 1;
    let half = (c[n] - c[0]) / n as f64;
    1.0 / (2.0 * half)
}

/// Static equilibrium on perfect straight track (statics, Newton's third law): every wheel carries
/// the static axle load split, (m_carbody + 2 m_bogie + 4 m_wheelset) g / 8, the track receives
/// Fz = −axle load, no lateral force or moment; and stepping 1 s at 350 km/h moves nothing.
#[test]
fn static_equilibrium_splits_axle_load_and_nothing_moves() {
    for law in [NormalLaw::PerWheelHertz, NormalLaw::PaperEq7] {
        static_equilibrium_with(law);
    }
}

fn static_equilibrium_with(law: NormalLaw) {
    println!("normal law {law:?}");
    let cfg = TrainConfig::ice3();
    let g = cfg.gravity_m_per_s2;
    let mut train = Train::new(
        cfg.clone(),
        VehicleSettings {
            normal_law: law,
            ..settings(350.0 / 3.6, TangentialMethod::Linear, 2e-3)
        },
    )
    .unwrap();
    let mut worst = 0.0f64;
    for k in 1..=train.wheelset_count() {
        let ct = cfg.car_type(&cfg.cars[(k - 1) / 4].car_type).unwrap();
        let q0 = static_wheel_load(ct, g);
        let m = train.wheelset_monitor(k).unwrap();
        let out = train.wheelset_output(k).unwrap();
        for side in 0..2 {
            worst = worst.max((m.q[side] - q0).abs() / q0);
        }
        assert!(
            (out.fz + 2.0 * q0).abs() / q0 < 1e-9,
            "k {k}: Fz {}",
            out.fz
        );
        assert!(out.fy.abs() < 1e-6 * q0, "k {k}: Fy {}", out.fy);
        assert!(out.mx.abs() < 1e-6 * q0, "k {k}: Mx {}", out.mx);
    }
    println!("static: worst relative wheel-load error {worst:.3e}");
    assert!(worst < 1e-9, "worst relative Q error {worst}");

    let q_start: Vec<CarVector> = train.cars().iter().map(|c| c.state.q).collect();
    let h = 5e-3;
    for i in 0..200 {
        train.step(i as f64 * h, h).unwrap();
    }
    let mut drift = 0.0f64;
    let mut acc = 0.0f64;
    for (c, car) in train.cars().iter().enumerate() {
        drift = drift.max((car.state.q - q_start[c]).amax());
        let (ay, az) = train.carbody_acceleration(c).unwrap();
        acc = acc.max(ay.abs()).max(az.abs());
    }
    println!("static: drift after 1 s {drift:.3e} m, carbody acceleration {acc:.3e} m/s²");
    assert!(drift < 1e-9, "drift {drift}");
    assert!(acc < 1e-6, "acceleration {acc}");
}

/// One carbody mode released from the static state (see `release_carbody_modes`).
struct ModalRelease {
    name: &'static str,
    /// Undamped frequency with the wheelsets' y and θz clamped (identifies the mode), Hz.
    f_clamped: f64,
    /// Nearest damped eigenvalue of the full 31-DOF linearised car: frequency Im λ/2π (Hz) and decay
    /// rate σ = −Re λ (1/s).
    f_eig: f64,
    sigma_eig: f64,
    /// From the simulated modal coordinate: frequency (zero crossings) and decay rate (least-squares
    /// fit of ln|η| at the half-cycle extrema), Hz and 1/s.
    f_sim: f64,
    sigma_sim: f64,
}

/// Bounce, pitch, lower and upper sway of the carbody of `cfg` at 1 m/s: modes identified by an
/// undamped analysis with the wheelsets' y and θz clamped; the car is released from its static state
/// displaced along each mode shape (1 mm) and its modal coordinate η = φᵀM(q − q_s) recorded for
/// `periods` periods; the reference is the damped eigenvalue of the full 31-DOF state matrix
/// [[0, I], [−M⁻¹K, −M⁻¹C]] (K = K_susp + K_c, C = C_susp + C_c, K_c and C_c the linearised contact
/// tangents of paper eq. 2) nearest to the clamped estimate. The anti-yaw dashpots are relaxed
/// (c → 0) by the callers: their Maxwell states are not in that state matrix. The speed is low so
/// that the creep forces hold the wheelsets (then the clamped and the full analyses agree too).
/// Eigenvalues of a real matrix by nalgebra's Schur decomposition with a bounded iteration count
/// (`complex_eigenvalues` iterates without bound and does not converge on the state matrix once the
/// stiff, damped wheel–rail contact is in it). The columns and rows of the velocity states are
/// scaled first, a similarity transform that leaves the eigenvalues unchanged but balances the
/// stiffness-sized and mass-sized blocks; then the tolerance is relaxed in steps if needed.
fn eigenvalues(a: DMatrix<f64>) -> Vec<nalgebra::Complex<f64>> {
    let n = a.nrows() / 2;
    let scale = a.view((n, 0), (n, n)).amax().sqrt().max(1.0);
    let mut b = a;
    for i in 0..n {
        for j in 0..2 * n {
            b[(n + i, j)] /= scale;
            b[(j, n + i)] *= scale;
        }
    }
    for eps in [f64::EPSILON, 1e-14, 1e-12] {
        if let Some(schur) = b.clone().try_schur(eps, 100_000) {
            return schur.complex_eigenvalues().iter().copied().collect();
        }
    }
    panic!("Schur decomposition of the car's state matrix did not converge");
}

fn release_carbody_modes(cfg: TrainConfig, periods: f64) -> Vec<ModalRelease> {
    const SPEED: f64 = 1.0;
    let h = 2e-3;
    // One Hertz spring per wheel: the paper's eq. 7b roll law k_θ|Δθ̂ − Δθ|^{3/2} has a zero tangent at
    // equilibrium yet locks the roll at any finite amplitude, so it has no linearisation to compare.
    let mut train = Train::new(
        cfg,
        VehicleSettings {
            normal_law: NormalLaw::PerWheelHertz,
            ..settings(SPEED, TangentialMethod::Linear, h)
        },
    )
    .unwrap();
    let car = &train.cars()[0];
    let q_s = car.state.q;
    let (k_c, c_c) = train.contact_tangents(0).unwrap();
    let k_full = car.model.stiffness + k_c;
    // Damped eigenvalues of the whole linearised car (all 31 DOFs, creep damping C_c included):
    // state matrix [[0, I], [−M⁻¹K, −M⁻¹C]].
    let c_full = car.model.damping + c_c;
    let a = DMatrix::from_fn(2 * CAR_DOFS, 2 * CAR_DOFS, |i, j| {
        if i < CAR_DOFS {
            if j == i + CAR_DOFS {
                1.0
            } else {
                0.0
            }
        } else {
            let r = i - CAR_DOFS;
            let mr = car.model.mass[r];
            if j < CAR_DOFS {
                -k_full[(r, j)] / mr
            } else {
                -c_full[(r, j - CAR_DOFS)] / mr
            }
        }
    });
    let damped: Vec<(f64, f64)> = eigenvalues(a)
        .iter()
        .filter(|l| l.im > 0.0)
        .map(|l| (l.im / (2.0 * std::f64::consts::PI), -l.re))
        .collect();
    let free: Vec<usize> = (0..CAR_DOFS)
        .filter(|&i| !(0..WHEELSETS).any(|w| i == wheelset(w) || i == wheelset(w) + 3))
        .collect();
    let n = free.len();
    let mass: Vec<f64> = free.iter().map(|&i| car.model.mass[i]).collect();
    let k = DMatrix::from_fn(n, n, |a, b| k_full[(free[a], free[b])]);
    let modes = natural_modes(&mass, &k);
    let share = |m: &vehicle_fmu::multibody::modal::Mode, dofs: &[usize]| -> f64 {
        dofs.iter()
            .map(|d| {
                let a = free.iter().position(|f| f == d).unwrap();
                mass[a] * m.shape[a] * m.shape[a]
            })
            .sum()
    };
    let pick = |dofs: &[usize]| -> usize {
        (0..n)
            .filter(|&i| modes[i].frequency_hz > 0.05 && modes[i].frequency_hz < 5.0)
            .max_by(|&a, &b| share(&modes[a], dofs).total_cmp(&share(&modes[b], dofs)))
            .unwrap()
    };
    let bounce = pick(&[CARBODY + body::Z]);
    let pitch = pick(&[CARBODY + body::RY]);
    let mut sway: Vec<usize> = (0..n)
        .filter(|&i| modes[i].frequency_hz > 0.05 && modes[i].frequency_hz < 5.0)
        .filter(|&i| share(&modes[i], &[CARBODY + body::Y, CARBODY + body::RX]) > 0.5)
        .collect();
    sway.sort_by(|&a, &b| modes[a].frequency_hz.total_cmp(&modes[b].frequency_hz));
    assert_eq!(sway.len(), 2, "expected a lower and an upper sway mode");
    let cases = [
        ("bounce", bounce),
        ("pitch", pitch),
        ("lower sway", sway[0]),
        ("upper sway", sway[1]),
    ];
    let start = train.save_state();
    let mut out = Vec::new();
    for (name, idx) in cases {
        train.restore_state(&start).unwrap();
        let mode = &modes[idx];
        // Largest carbody component 1 mm (or 1 mrad): small amplitude, linear range.
        let scale = 1e-3
            / (0..5)
                .map(|d| {
                    let a = free.iter().position(|&f| f == CARBODY + d).unwrap();
                    mode.shape[a].abs()
                })
                .fold(0.0, f64::max);
        let mut q = q_s;
        for (a, &i) in free.iter().enumerate() {
            q[i] += scale * mode.shape[a];
        }
        train.set_car_motion(0, q, CarVector::zeros()).unwrap();
        let steps = (periods / mode.frequency_hz / h).ceil() as usize;
        let mut ts = Vec::with_capacity(steps);
        let mut eta = Vec::with_capacity(steps);

        for i in 0..steps {
            train.step(i as f64 * h, h).unwrap();
            let q = &train.cars()[0].state.q;
            // Modal coordinate η = φᵀ M (q − q_s).
            let e: f64 = free
                .iter()
                .enumerate()
                .map(|(a, &d)| mode.shape[a] * mass[a] * (q[d] - q_s[d]))
                .sum();
            ts.push((i + 1) as f64 * h);
            eta.push(e);
        }
        let crossings = zero_crossings(&ts, &eta);
        let f_sim = frequency_from_crossings(&crossings);
        // The damped eigenvalue of the full car nearest to the clamped undamped estimate.
        let (f_eig, sigma_eig) = damped
            .iter()
            .copied()
            .min_by(|a, b| {
                (a.0 - mode.frequency_hz)
                    .abs()
                    .total_cmp(&(b.0 - mode.frequency_hz).abs())
            })
            .unwrap();
        // Decay: ln of the largest |η| in each half-cycle between successive crossings, against its
        // time, fitted by least squares.
        let mut pts = Vec::new();
        for w in crossings.windows(2) {
            let (i0, i1) = ((w[0] / h) as usize, (w[1] / h) as usize);
            if let Some(i) =
                (i0..i1.min(eta.len())).max_by(|&a, &b| eta[a].abs().total_cmp(&eta[b].abs()))
            {
                pts.push((ts[i], eta[i].abs().ln()));
            }
        }
        let n = pts.len() as f64;
        let (mt, ml) = (
            pts.iter().map(|p| p.0).sum::<f64>() / n,
            pts.iter().map(|p| p.1).sum::<f64>() / n,
        );
        let slope = pts.iter().map(|p| (p.0 - mt) * (p.1 - ml)).sum::<f64>()
            / pts.iter().map(|p| (p.0 - mt) * (p.0 - mt)).sum::<f64>();
        out.push(ModalRelease {
            name,
            f_clamped: mode.frequency_hz,
            f_eig,
            sigma_eig,
            f_sim,
            sigma_sim: -slope,
        });
    }
    out
}

/// Frequencies: the simulated free vibration of bounce, pitch, lower and upper sway vs the eigenvalue
/// analysis of the same matrices (`release_carbody_modes`). Suspension damping is removed and the
/// anti-yaw dashpots relaxed so that the modes are lightly damped and the crossings clean.
#[test]
fn natural_frequencies_match_eigen_analysis() {
    let cfg = one_car(|t| {
        t.primary.damping_ns_per_m = [0.0; 3];
        t.secondary.damping_ns_per_m = [0.0; 3];
        t.anti_yaw.damping_ns_per_m = 1e-3;
    });
    for m in release_carbody_modes(cfg, 4.0) {
        let err = (m.f_sim - m.f_eig).abs() / m.f_eig;
        println!(
            "{}: eigen (clamped wheelsets, undamped) {:.4} Hz, eigen (full, damped) {:.4} Hz, simulated {:.4} Hz, rel. error {err:.2e}",
            m.name, m.f_clamped, m.f_eig, m.f_sim
        );
        assert!(err < 0.005, "{}: {} vs {}", m.name, m.f_sim, m.f_eig);
    }
}

/// Damping: with the ICE 3's primary and secondary dampers, bounce, pitch and lower sway released
/// from the static state decay at the rate σ = −Re λ of their damped eigenvalue (same matrices,
/// `release_carbody_modes`; the anti-yaw dashpots relaxed). This checks the suspension damping C and
/// the creep damping C_c of the simulation against the linear analysis. The upper sway is left out:
/// its damped eigenvalue cannot be identified by frequency alone (the clamped estimate 1.018 Hz is
/// nearest to the pitch eigenvalue, 1.084 Hz; the candidates at 0.93 and 0.70 Hz have ζ ≈ 0.3 and
/// 0.5), and so heavily damped a release is overtaken by the lower sway within a cycle, so a
/// single-mode fit does not apply. Identifying it needs the eigenvectors.
#[test]
fn carbody_modes_decay_at_the_eigenvalue_rate() {
    let cfg = one_car(|t| t.anti_yaw.damping_ns_per_m = 1e-3);
    for m in release_carbody_modes(cfg, 3.0)
        .into_iter()
        .filter(|m| m.name != "upper sway")
    {
        let err_s = (m.sigma_sim - m.sigma_eig).abs() / m.sigma_eig;
        let err_f = (m.f_sim - m.f_eig).abs() / m.f_eig;
        println!(
            "{}: damped eigenvalue {:.4} Hz, σ {:.4} 1/s (ζ {:.3}); simulated {:.4} Hz, σ {:.4} 1/s; rel. errors {err_f:.2e}, {err_s:.2e}",
            m.name,
            m.f_eig,
            m.sigma_eig,
            m.sigma_eig / (m.sigma_eig.hypot(2.0 * std::f64::consts::PI * m.f_eig)),
            m.f_sim,
            m.sigma_sim
        );
        assert!(err_f < 0.005, "{}: {} vs {} Hz", m.name, m.f_sim, m.f_eig);
        assert!(
            err_s < 0.02,
            "{}: σ {} vs {}",
            m.name,
            m.sigma_sim,
            m.sigma_eig
        );
    }
}

/// Kinematic oscillation (Klingel 1883): a wheelset free of lateral and yaw restraint, rolling slowly
/// with a small lateral offset, follows a sinusoid of wavelength L = 2π sqrt(r0 b0 / γe), b0 half the
/// distance between the contact points of the centred wheelset (from the contact module) and γe
/// the equivalent conicity (from the contact module's harmonic linearisation, EN 15302).
/// A conical (1:20) tread with a flange is used, on the UIC60 rail: its Δr is linear, so γe is the cone
/// slope at every amplitude and the wavelength is unambiguous. (S1002/UIC60 has a contact-point jump
/// below 1 mm that makes γe vary by a factor 3 with the amplitude.)
#[test]
fn free_wheelsets_oscillate_with_klingel_wavelength() {
    let cone = 0.05;
    let dir = std::env::temp_dir().join(format!("viaduct-vehicle-klingel-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("cone_1_20.csv");
    // Wheel profile convention of contact::profile: s toward the flange, h = radius increase.
    let mut csv = String::from("# s_m h_m: 1:20 cone, parabolic flange from s = 35 mm\n");
    for i in 0..=130 {
        let s = -0.065 + i as f64 * 1e-3;
        let flange = if s > 0.035 {
            30.0 * (s - 0.035) * (s - 0.035)
        } else {
            0.0
        };
        csv.push_str(&format!("{s:.6} {:.9}\n", cone * s + flange));
    }
    std::fs::write(&path, csv).unwrap();
    let mut cfg = one_car(|t| {
        t.primary.stiffness_n_per_m[0] = 0.0;
        t.primary.stiffness_n_per_m[1] = 0.0;
        t.primary.damping_ns_per_m = [0.0; 3];
    });
    cfg.contact.wheel_profile = path.display().to_string();
    let v = 5.0;
    let h = 2e-3;
    // The kinematic coupling needs the yaw-angle term of the lateral creepage, which the paper's
    // printed eq. 5b omits (on by default, set here explicitly): with it off a yawed wheelset feels
    // no lateral creep at all and there is no kinematic oscillation.
    let mut train = Train::new(
        cfg,
        VehicleSettings {
            yaw_angle_creepage: true,
            ..settings(v, TangentialMethod::Linear, h)
        },
    )
    .unwrap();
    std::fs::remove_dir_all(&dir).ok();
    let offset = 2.0e-3;
    let contact = train.contact_model(0).clone();
    let g0 = contact.geometry(0.0).unwrap();
    let gp = contact.geometry(offset).unwrap();
    let r0 = train.cars()[0].model.geometry.r0;
    let b0 = 0.5 * (g0.contact[0].y_wheelset - g0.contact[1].y_wheelset);
    let gamma_e = equivalent_conicity(&contact.table, offset).unwrap();
    let klingel = 2.0 * std::f64::consts::PI * (r0 * b0 / gamma_e).sqrt();
    // Offset each wheelset with the height and roll the profiles impose there (paper eq. 6).
    let mut q = train.cars()[0].state.q;
    for w in 0..WHEELSETS {
        q[wheelset(w)] += offset;
        q[wheelset(w) + 1] += gp.dz_hat - g0.dz_hat;
        q[wheelset(w) + 2] += gp.droll_hat - g0.droll_hat;
    }
    train.set_car_motion(0, q, CarVector::zeros()).unwrap();
    let steps = (2.6 * klingel / v / h).ceil() as usize;
    let (mut xs, mut ys) = (Vec::new(), Vec::new());
    for i in 0..steps {
        train.step(i as f64 * h, h).unwrap();
        xs.push(train.wheelset_x(1).unwrap());
        ys.push(train.wheelset_monitor(1).unwrap().dy);
    }
    let c = zero_crossings(&xs, &ys);
    assert!(c.len() >= 4, "too few crossings: {c:?}");
    let wavelength = 1.0 / frequency_from_crossings(&c);
    let err = (wavelength - klingel).abs() / klingel;
    println!(
        "Klingel: γe {gamma_e:.4} (cone {cone}), b0 {b0:.4} m, L_klingel {klingel:.3} m, simulated {wavelength:.3} m, rel. error {err:.2e}"
    );
    assert!(err < 0.03, "{wavelength} vs {klingel}");
}

/// Lateral track bump y(x) = A/2 (1 − cos 2π(x − x_b)/λ) over one wavelength, fed as `docs/interface.md`
/// inputs with their exact rates and slopes. Small amplitudes: the response is linear in A
/// (superposition); after the bump the carbody lateral acceleration decays through the suspension
/// damping, faster with the secondary lateral dampers than without. "Small" means below the first
/// contact-point jump of S1002 on UIC60 1:40 (between Δy = 0.2 and 0.3 mm, see docs/contact.md):
/// with the kinematic yaw coupling on (the default) the wheelsets' relative motion reaches it for
/// bumps of 0.25 mm (measured: 0.25 vs 0.5 mm deviate by 117 % of the peak). With the stiff primary
/// guidance of the shipped train (85 / 15 MN/m per axlebox, resources/ice3.md) the wheelsets follow
/// the bump more closely and 0.05 vs 0.1 mm already deviate by 2.4 %, so the pair is 0.025 vs 0.05 mm.
#[test]
fn lateral_bump_response_is_linear_and_decays() {
    let v = 300.0 / 3.6;
    let h = 2e-3;
    let (xb, lambda) = (10.0, 20.0);
    let run = |cfg: TrainConfig, a: f64, t_end: f64| -> Vec<f64> {
        let mut train = Train::new(cfg, settings(v, TangentialMethod::Linear, h)).unwrap();
        let steps = (t_end / h).round() as usize;
        let mut ay = Vec::with_capacity(steps);
        let k_pi = 2.0 * std::f64::consts::PI / lambda;
        for i in 0..steps {
            let t = i as f64 * h;
            for k in 1..=train.wheelset_count() {
                let x = train.wheelset_x(k).unwrap();
                let s = x - xb;
                let (y, dy, ddy) = if (0.0..lambda).contains(&s) {
                    (
                        0.5 * a * (1.0 - (k_pi * s).cos()),
                        0.5 * a * k_pi * (k_pi * s).sin(),
                        0.5 * a * k_pi * k_pi * (k_pi * s).cos(),
                    )
                } else {
                    (0.0, 0.0, 0.0)
                };
                let value = TrackKinematics {
                    y,
                    rz: dy,
                    vy: v * dy,
                    ..TrackKinematics::default()
                };
                let slope = TrackKinematics {
                    y: v * dy,
                    rz: v * ddy,
                    vy: v * v * ddy,
                    ..TrackKinematics::default()
                };
                train.set_track_input(k, value, slope).unwrap();
            }
            train.step(t, h).unwrap();
            ay.push(train.carbody_acceleration(0).unwrap().0);
        }
        ay
    };
    let cfg = one_car(|_| {});
    let t_end = 4.0;
    let a1 = run(cfg.clone(), 0.025e-3, t_end);
    let a2 = run(cfg.clone(), 0.05e-3, t_end);
    let peak2 = a2.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let dev = a1
        .iter()
        .zip(&a2)
        .fold(0.0f64, |m, (x, y)| m.max((2.0 * x - y).abs()));
    println!(
        "bump: peak ay {peak2:.4e} m/s², linearity deviation {:.3e}",
        dev / peak2
    );
    assert!(peak2 > 0.0);
    assert!(
        dev < 0.02 * peak2,
        "nonlinear: deviation {dev} of peak {peak2}"
    );

    let window_peak = |a: &[f64], t0: f64, t1: f64| {
        a[(t0 / h) as usize..(t1 / h) as usize]
            .iter()
            .fold(0.0f64, |m, x| m.max(x.abs()))
    };
    let decay_damped = window_peak(&a2, 3.0, 4.0) / window_peak(&a2, 0.0, 1.0);
    let undamped_cfg = one_car(|t| t.secondary.damping_ns_per_m[1] = 0.0);
    let a3 = run(undamped_cfg, 0.05e-3, t_end);
    let decay_undamped = window_peak(&a3, 3.0, 4.0) / window_peak(&a3, 0.0, 1.0);
    println!("bump: late/early peak ratio {decay_damped:.3} with, {decay_undamped:.3} without secondary lateral dampers");
    assert!(decay_damped < 0.2, "ratio {decay_damped}");
    assert!(decay_undamped > decay_damped);
}

/// A lateral step far beyond the flange clearance must stop the run with an error naming the car,
/// the wheelset and the time (paper A9 forbids separation).
#[test]
fn derailment_is_reported_with_car_wheelset_and_time() {
    // Rigid rails: the rails themselves step sideways (a track layer would follow the step of its
    // base through its springs and the layer's inertia).
    let mut cfg = one_car(|_| {});
    cfg.track_layer = None;
    let mut train = Train::new(cfg, settings(300.0 / 3.6, TangentialMethod::Linear, 2e-3)).unwrap();
    let h = 2e-3;
    let mut err = None;
    for i in 0..500 {
        for k in 1..=4 {
            let y = if i > 10 { 0.05 } else { 0.0 };
            let value = TrackKinematics {
                y,
                ..TrackKinematics::default()
            };
            train
                .set_track_input(k, value, TrackKinematics::default())
                .unwrap();
        }
        if let Err(e) = train.step(i as f64 * h, h) {
            err = Some(e);
            break;
        }
    }
    let e = err.expect("a 50 mm lateral step must fail");
    let msg = e.to_string();
    println!("failure message: {msg}");
    assert!(matches!(e, VehicleError::Contact { .. }), "{msg}");
    assert!(
        msg.contains("car1") && msg.contains("wheelset") && msg.contains("t = "),
        "{msg}"
    );
    // ... and the value: the lateral shift that left the table.
    assert!(
        msg.contains("dy = ") && msg.contains("outside the tabulated range"),
        "{msg}"
    );
}

/// Rollback (FMU get/set state): restoring a snapshot and repeating the same steps gives the same
/// bits (determinism).
#[test]
fn save_restore_reproduces_bits() {
    let mut train = Train::new(
        one_car(|_| {}),
        settings(300.0 / 3.6, TangentialMethod::Linear, 1e-3),
    )
    .unwrap();
    let mut q = train.cars()[0].state.q;
    q[CARBODY + body::Y] += 1e-3;
    q[wheelset(0)] += 5e-4;
    train.set_car_motion(0, q, CarVector::zeros()).unwrap();
    let h = 5e-3;
    for i in 0..20 {
        train.step(i as f64 * h, h).unwrap();
    }
    let snap = train.save_state();
    // The state carries the contact Jacobians the next step starts with: restoring must give
    // them back, in memory and through bytes.
    assert!(snap.cars[0].jacobian.is_some());
    for i in 20..40 {
        train.step(i as f64 * h, h).unwrap();
    }
    let first = train.save_state();
    train.restore_state(&snap).unwrap();
    for i in 20..40 {
        train.step(i as f64 * h, h).unwrap();
    }
    assert_eq!(train.save_state(), first);

    // Through bytes (fmi2SerializeFMUstate), into a freshly built train.
    let mut bytes = Vec::new();
    snap.write_bytes(&mut bytes);
    let mut other = Train::new(
        one_car(|_| {}),
        settings(300.0 / 3.6, TangentialMethod::Linear, 1e-3),
    )
    .unwrap();
    other.restore_bytes(&bytes).unwrap();
    assert_eq!(other.save_state(), snap);
    for i in 20..40 {
        other.step(i as f64 * h, h).unwrap();
    }
    assert_eq!(other.save_state(), first);
    assert!(other.restore_bytes(&bytes[..bytes.len() - 8]).is_err());
}

/// Initialisation against a displaced track (as the FMU does with the bridge's static deflection at
/// t = 0): after `equilibrate` the loads on the track balance the train's weight (statics) and
/// stepping with the same held inputs moves nothing.
#[test]
fn equilibrium_on_displaced_track_balances_weight_and_holds() {
    let cfg = TrainConfig::ice3();
    let g = cfg.gravity_m_per_s2;
    let weight: f64 = cfg
        .cars
        .iter()
        .map(|c| 8.0 * static_wheel_load(cfg.car_type(&c.car_type).unwrap(), g))
        .sum();
    // Default normal law (one Hertz spring per wheel); with the paper's eq. 7b roll law this static
    // problem stalls in Newton (see VehicleSettings::normal_law).
    let mut train = Train::new(cfg, settings(300.0 / 3.6, TangentialMethod::Linear, 2e-3)).unwrap();
    for k in 1..=train.wheelset_count() {
        // A smooth deflected shape: lateral 1–2 mm, vertical −3…−5 mm, roll 0.1 mrad.
        let s = (k as f64 * 0.1).sin();
        let value = TrackKinematics {
            y: 1.5e-3 + 0.5e-3 * s,
            z: -4e-3 + 1e-3 * s,
            rx: 1e-4,
            ..TrackKinematics::default()
        };
        train
            .set_track_input(k, value, TrackKinematics::default())
            .unwrap();
    }
    train.equilibrate().unwrap();
    let fz: f64 = (1..=train.wheelset_count())
        .map(|k| train.wheelset_output(k).unwrap().fz)
        .sum();
    println!("displaced track: ΣFz {fz:.6} N, weight {weight:.6} N");
    assert!(
        (fz + weight).abs() < 1e-9 * weight,
        "ΣFz {fz} vs weight {weight}"
    );
    let q_start: Vec<CarVector> = train.cars().iter().map(|c| c.state.q).collect();
    let h = 5e-3;
    for i in 0..100 {
        train.step(i as f64 * h, h).unwrap();
    }
    let drift = train
        .cars()
        .iter()
        .zip(&q_start)
        .map(|(c, q0)| (c.state.q - q0).amax())
        .fold(0.0f64, f64::max);
    println!("displaced track: drift after 0.5 s {drift:.3e} m");
    assert!(drift < 1e-9, "drift {drift}");
}

/// A sudden 20 mm drop of the track under the front wheelset makes its wheels lose contact: the step
/// must fail with a wheel-unloading error naming car, wheelset and time (paper A9 forbids
/// separation), and the train must stay at the last good state.
#[test]
fn wheel_unloading_is_reported_and_state_kept() {
    let mut train = Train::new(
        one_car(|_| {}),
        settings(300.0 / 3.6, TangentialMethod::Linear, 1e-3),
    )
    .unwrap();
    let before = train.save_state();
    let value = TrackKinematics {
        z: -0.02,
        ..TrackKinematics::default()
    };
    train
        .set_track_input(1, value, TrackKinematics::default())
        .unwrap();
    let e = train
        .step(0.0, 1e-3)
        .expect_err("a 20 mm drop must unload the wheels");
    let msg = e.to_string();
    println!("failure message: {msg}");
    assert!(
        matches!(
            &e,
            VehicleError::Contact {
                source: vehicle_fmu::contact::ContactError::WheelUnloading { .. },
                wheelset: 1,
                ..
            }
        ),
        "{msg}"
    );
    assert!(msg.contains("car1") && msg.contains("t = 0.001"), "{msg}");
    // ... and the value: the normal force that reached zero.
    assert!(
        msg.contains("normal force") && msg.contains(" N <= 0"),
        "{msg}"
    );
    // Failed step: the state is the one before it (inputs aside, which the caller set).
    let after = train.save_state();
    assert_eq!(after.cars, before.cars);
    assert_eq!(train.time(), 0.0);
}
