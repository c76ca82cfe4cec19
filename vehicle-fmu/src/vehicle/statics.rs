//! Static equilibrium of one car on the track at the start time (paper §3: the run starts without
//! a start-up transient): zero velocities, K q = weight + F_c(q), the anti-yaw dashpots relaxed and
//! the lagged normal forces iterated to consistency with q.
//!
//! Why it needs care. Without creep forces from motion, the lateral position of a wheelset on the
//! rails is held only by the gravitational stiffness of the contact geometry, much of it cancelled by
//! the spin creep force (for S1002 on UIC60 1:40 the net lateral stiffness is of the order of
//! 1e5–1e6 N/m, against primary stiffnesses of 1e6–1e7 N/m), and the contact-point jumps of these
//! profiles make the lateral force non-monotone over fractions of a millimetre. Rigid-body motions of
//! the whole car cost no suspension force at all (they are the null space of K). So plain Newton
//! started from the nominal position on a laterally displaced track leaves the flange clearance.
//!
//! The solve therefore (a) starts from the straight-track equilibrium moved rigidly with the track —
//! each wheelset with its own track section, each bogie with the line through its two wheelsets, the
//! carbody with the line through its two bogies — which for a uniformly displaced track *is* the
//! solution (the relative states are unchanged); and (b) removes the remainder by pseudo-transient
//! continuation (Kelley & Keyes 1998, SIAM J. Numer. Anal. 35(2) 508–523): (J + σ M) Δq = −r with
//! σ adapted by switched evolution relaxation (σ ← σ ‖r_new‖/‖r_old‖, Mulder & van Leer 1985),
//! raised tenfold when no trial step lowers the residual (each step is backtracked; when the
//! continuation step fails, the plain Newton step, a descent direction of ‖r‖, is tried with a deep
//! line search, because at the kinks of the interpolated contact tables the pseudo-mass direction
//! need not descend). The Jacobian is that of the consistent static forces (creep forces following
//! the normal forces), so Newton converges quadratically near the root. The pseudo-mass term only
//! shapes the path: the residual is the true one, so the converged q is the exact equilibrium.
//! (c) If that fails (a rough track, wheelsets across the contact-point jumps), the car's own
//! damped dynamics are run against the held track until it is at rest (dynamic relaxation), and
//! (b) is repeated from there. A stalled continuation is accepted only with a residual below
//! `STALL_TOLERANCE` of the carbody's weight.
//!
//! Measured (tests/static_equilibrium.rs, 8-car ICE 3): uniform shift → q shifted exactly, loads
//! unchanged to 1e-14; deflected-bridge half-sines and a 2 mm rough alignment → ΣFz = weight to
//! 1e-13 and no drift when stepping. With the yaw-angle creepage on, (a)+(b) suffice (≈ 1 ms for 8
//! cars); with it off, the rough cases go through (c) (≈ 1 s).

use super::car::{generalized, relative_state, Car, CarState, CarStepError};
use super::track::{TrackInput, TrackKinematics};
use crate::contact::{ContactError, WheelsetContact, WheelsetForces, WheelsetRelativeState};
use crate::multibody::layout::{body, bogie, wheelset, CarGeometry, BOGIES, CARBODY};
use crate::multibody::layout::{WHEELSETS, WHEELSET_DOFS};
use crate::multibody::{CarMatrices, CarMatrix, CarVector, ANTI_YAW_PER_CAR};
use nalgebra::{SMatrix, LU};
use std::f64::consts::PI;

/// Lagged normal forces [left, right] of the four wheelsets, N.
type Lags = [[f64; 2]; WHEELSETS];

/// Contact results and residual r = K q − weight − F_c(q) at one q.
struct StaticEval {
    forces: [WheelsetForces; WHEELSETS],
    /// The lags the final forces were evaluated with (kept for bitwise recomputation).
    lags: Lags,
    fc: CarVector,
    r: CarVector,
}

/// Initial pseudo-mass factor σ0 = (2π · 1 Hz)², 1/s²: below the carbody's suspension modes, so the
/// first steps are damped where the car is soft against the ground and barely so elsewhere.
const SIGMA_START: f64 = (2.0 * PI) * (2.0 * PI);
/// Floor of σ, (2π · 0.01 Hz)², 1/s²: keeps J + σ M regular where the paper's eq. 7b roll law has a
/// zero tangent (symmetric straight track); negligible against every physical stiffness.
const SIGMA_FLOOR: f64 = (2.0 * PI * 0.01) * (2.0 * PI * 0.01);
/// Above this σ (1/s², periods of hours) the continuation has stalled.
const SIGMA_MAX: f64 = 1.0e12;
const MAX_ITERATIONS: usize = 400;
/// Residual accepted when the continuation stalls, as a fraction of the heaviest body's weight:
/// 1e-6 of the carbody's weight (≈ 0.5 N on the ICE 3) unbalanced gives a start-up acceleration
/// below 1e-5 m/s², four orders below the carbody accelerations of interest.
const STALL_TOLERANCE: f64 = 1.0e-6;

/// The straight-track equilibrium `q_ref` moved rigidly with the track sections under the wheelsets
/// (A1 small displacements: a line y = y0 + s x is followed by a body with Δy = y0, Δθz = s, and
/// z = z0 + s x by Δz = z0, Δθy = −s, see `layout::PointMap`).
pub fn follow_track(
    geom: &CarGeometry,
    q_ref: &CarVector,
    tracks: &[TrackKinematics; WHEELSETS],
) -> CarVector {
    let mut q = *q_ref;
    for (w, t) in tracks.iter().enumerate() {
        let o = wheelset(w);
        q[o + wheelset::Y] += t.y;
        q[o + wheelset::Z] += t.z;
        q[o + wheelset::RX] += t.rx;
        q[o + wheelset::RZ] += t.rz;
    }
    // (mean, slope) of the line through (xa, ya) and (xb, yb).
    let line = |xa: f64, ya: f64, xb: f64, yb: f64| (0.5 * (ya + yb), (ya - yb) / (xa - xb));
    // Per body: [Δy, Δz, Δθx, Δθy, Δθz].
    let mut bogies = [[0.0; 5]; BOGIES];
    for (b, d) in bogies.iter_mut().enumerate() {
        let (f, r) = (&tracks[2 * b], &tracks[2 * b + 1]);
        let (xf, xr) = (geom.wheelset_x(2 * b), geom.wheelset_x(2 * b + 1));
        let (y, yaw) = line(xf, f.y, xr, r.y);
        let (z, pitch) = line(xf, f.z, xr, r.z);
        *d = [y, z, 0.5 * (f.rx + r.rx), -pitch, yaw];
    }
    let (xf, xr) = (geom.bogie_x(0), geom.bogie_x(1));
    let (y, yaw) = line(xf, bogies[0][0], xr, bogies[1][0]);
    let (z, pitch) = line(xf, bogies[0][1], xr, bogies[1][1]);
    let carbody = [y, z, 0.5 * (bogies[0][2] + bogies[1][2]), -pitch, yaw];
    let put = |q: &mut CarVector, o: usize, d: &[f64; 5]| {
        q[o + body::Y] += d[0];
        q[o + body::Z] += d[1];
        q[o + body::RX] += d[2];
        q[o + body::RY] += d[3];
        q[o + body::RZ] += d[4];
    };
    put(&mut q, CARBODY, &carbody);
    for (b, d) in bogies.iter().enumerate() {
        put(&mut q, bogie(b), d);
    }
    q
}

/// Forces of wheelset `w` at relative state `s` with its normal forces iterated to consistency with
/// the state, starting from `lag` (in the static problem the one-step lag of paper §2.5.4 has no
/// meaning, so F_c(q) is made a plain function of q). Returns the forces and the lag they used.
fn consistent_forces(
    contact: &WheelsetContact,
    s: &WheelsetRelativeState,
    lag: [f64; 2],
) -> Result<(WheelsetForces, [f64; 2]), ContactError> {
    let mut lag = lag;
    let mut f = contact.forces(s, lag)?;
    for _ in 0..3 {
        lag = f.normal;
        f = contact.forces(s, lag)?;
    }
    Ok((f, lag))
}

/// Contact forces and residual at q.
fn evaluate(
    m: &CarMatrices,
    contact: &WheelsetContact,
    tracks: &[TrackKinematics; WHEELSETS],
    q: &CarVector,
    start: &Lags,
) -> Result<StaticEval, CarStepError> {
    let v = CarVector::zeros();
    let mut forces = [WheelsetForces::default(); WHEELSETS];
    let mut lags = *start;
    let mut fc = CarVector::zeros();
    for w in 0..WHEELSETS {
        let s = relative_state(q, &v, w, &tracks[w], 0.0);
        let (f, lag) = consistent_forces(contact, &s, lags[w])
            .map_err(|error| CarStepError::Contact { wheelset: w, error })?;
        forces[w] = f;
        lags[w] = lag;
        fc.fixed_rows_mut::<WHEELSET_DOFS>(wheelset(w))
            .copy_from_slice(&generalized(&f));
    }
    let r = m.stiffness * q - m.gravity - fc;
    Ok(StaticEval {
        forces,
        lags,
        fc,
        r,
    })
}

/// Forward-difference Jacobian d(fy, fz, mx, mz)/d(y, z, θx, θz) of wheelset `w` of the consistent
/// static forces: unlike the dynamic step's Jacobian (lag held, paper eq. 2) it includes the change
/// of the creep forces with the normal forces (T ∝ N^{2/3} through the Hertz ellipse), without which
/// Newton converges only linearly here.
fn static_jacobian(
    contact: &WheelsetContact,
    q: &CarVector,
    w: usize,
    track: &TrackKinematics,
    e: &StaticEval,
) -> Result<SMatrix<f64, WHEELSET_DOFS, WHEELSET_DOFS>, ContactError> {
    const DELTA: f64 = 1.0e-8;
    let s0 = relative_state(q, &CarVector::zeros(), w, track, 0.0);
    let f0 = generalized(&e.forces[w]);
    let mut jac = SMatrix::<f64, WHEELSET_DOFS, WHEELSET_DOFS>::zeros();
    for col in 0..WHEELSET_DOFS {
        let mut s = s0;
        match col {
            0 => s.dy += DELTA,
            1 => s.dz += DELTA,
            2 => s.drx += DELTA,
            _ => s.drz += DELTA,
        }
        let (f, _) = consistent_forces(contact, &s, e.lags[w])?;
        let f = generalized(&f);
        for row in 0..WHEELSET_DOFS {
            jac[(row, col)] = (f[row] - f0[row]) / DELTA;
        }
    }
    Ok(jac)
}

/// Pseudo-transient continuation from `q0` to the static equilibrium (see the module doc).
fn relax(
    m: &CarMatrices,
    contact: &WheelsetContact,
    tracks: &[TrackKinematics; WHEELSETS],
    q0: CarVector,
    tolerance: f64,
) -> Result<(CarVector, StaticEval), CarStepError> {
    let mut q = q0;
    let mut e = evaluate(
        m,
        contact,
        tracks,
        &q,
        &[contact.static_normal(); WHEELSETS],
    )?;
    let force_tolerance = 1e-12 * m.gravity.amax();
    let mut sigma = SIGMA_START;
    let mut last = f64::INFINITY;
    let mut last_error = None;
    for _ in 0..MAX_ITERATIONS {
        if e.r.amax() < force_tolerance {
            return Ok((q, e));
        }
        let mut j = m.stiffness;
        for (w, track) in tracks.iter().enumerate() {
            let block = static_jacobian(contact, &q, w, track, &e)
                .map_err(|error| CarStepError::Contact { wheelset: w, error })?;
            let o = wheelset(w);
            let mut sub = j.fixed_view_mut::<WHEELSET_DOFS, WHEELSET_DOFS>(o, o);
            sub -= block;
        }
        let direction = |sigma: f64| -> Option<CarVector> {
            let mut dq = -e.r;
            LU::new(j + CarMatrix::from_diagonal(&(m.mass * sigma)))
                .solve_mut(&mut dq)
                .then_some(dq)
        };
        // Backtracking along a direction: the first of dq, dq/2, … (down to 2^-(halvings)) that
        // lowers the residual norm. A step that loses a contact counts as a failed trial.
        let mut search = |dq: &CarVector, halvings: usize| {
            let mut scale = 1.0;
            for _ in 0..=halvings {
                let q_try = q + scale * dq;
                match evaluate(m, contact, tracks, &q_try, &e.lags) {
                    Ok(t) if t.r.norm() < e.r.norm() => return Some((q_try, t, scale)),
                    Ok(_) => {}
                    Err(err) => last_error = Some(err),
                }
                scale *= 0.5;
            }
            None
        };
        // The continuation step; if it fails, the Newton step (σ at its floor, a descent direction
        // of ‖r‖ wherever F_c is differentiable) with a deep line search: at the kinks of the
        // interpolated contact tables the pseudo-mass direction need not descend.
        let mut accepted = direction(sigma).and_then(|dq| search(&dq, 3).map(|a| (a, dq)));
        if accepted.is_none() && sigma > SIGMA_FLOOR {
            if let Some(dq) = direction(SIGMA_FLOOR) {
                accepted = search(&dq, 30).map(|a| (a, dq));
            }
        }
        match accepted {
            Some(((q_new, t, _scale), dq)) => {
                // Switched evolution relaxation: σ falls with the residual, to Newton near the root.
                sigma = (sigma * t.r.norm() / e.r.norm()).max(SIGMA_FLOOR);
                // Converged when the whole (near-)Newton correction is below the tolerance, not a
                // backtracked fraction of it.
                last = dq.amax();
                q = q_new;
                e = t;
                if last < tolerance && sigma == SIGMA_FLOOR {
                    return Ok((q, e));
                }
            }
            None => {
                sigma *= 10.0;
                if sigma > SIGMA_MAX {
                    break;
                }
            }
        }
    }
    // Stalled (no trial step lowers the residual: a kink of the interpolated tables, or the zero
    // roll tangent of the eq. 7b law): accept a residual that is physically nil.
    if e.r.amax() <= STALL_TOLERANCE * m.gravity.amax() {
        return Ok((q, e));
    }
    Err(last_error
        .filter(|_| sigma > SIGMA_MAX)
        .unwrap_or(CarStepError::NoConvergence {
            iterations: MAX_ITERATIONS,
            correction: last,
        }))
}

/// Fixed-point iterations of the static solve with a track layer (rail position ← layer deflection
/// under the wheelset loads ← car equilibrium on the rails). The car is soft against the track
/// (suspension ~1e6 N/m against ~1e8 N/m layers), so the loads barely change with the rail position
/// and the iteration contracts by orders of magnitude per pass.
const LAYER_PASSES: usize = 30;
/// Convergence of those iterations: largest change of a rail coordinate, m or rad.
const LAYER_TOLERANCE: f64 = 1.0e-13;

impl Car {
    /// Static equilibrium on the track at time t (module doc). The first call (on the undeformed
    /// straight track, from `Train::new`) is kept as the reference later solves start from. With a
    /// track layer, the rails settle under the wheelset loads: the car's equilibrium is solved on
    /// the deflected rails until rails and loads agree.
    pub fn solve_static(
        &mut self,
        contact: &WheelsetContact,
        inputs: &[TrackInput],
        t: f64,
        tolerance: f64,
    ) -> Result<(), CarStepError> {
        let Some(layer) = self.layer else {
            return self.solve_static_on(contact, inputs, t, tolerance);
        };
        let bases: [TrackKinematics; WHEELSETS] = std::array::from_fn(|w| TrackKinematics {
            vy: 0.0,
            vz: 0.0,
            wx: 0.0,
            ..inputs[w].at(t)
        });
        let mut rails: [TrackInput; WHEELSETS] = std::array::from_fn(|w| TrackInput {
            value: bases[w],
            slope: TrackKinematics::default(),
            t_ref: t,
        });
        let mut states = [super::track_layer::LayerState::default(); WHEELSETS];
        for _ in 0..LAYER_PASSES {
            self.solve_static_on(contact, &rails, t, tolerance)?;
            let mut change: f64 = 0.0;
            for w in 0..WHEELSETS {
                states[w] = layer.static_state(&bases[w], &self.state.contact[w].on_track);
                let rail = super::track_layer::TrackLayer::rail_kinematics(&bases[w], &states[w]);
                let old = rails[w].value;
                change = change
                    .max((rail.y - old.y).abs())
                    .max((rail.z - old.z).abs())
                    .max((rail.rx - old.rx).abs());
                rails[w].value = rail;
            }
            if change < LAYER_TOLERANCE {
                break;
            }
        }
        self.solve_static_on(contact, &rails, t, tolerance)?;
        for w in 0..WHEELSETS {
            states[w] = layer.static_state(&bases[w], &self.state.contact[w].on_track);
        }
        self.state.layer = states;
        Ok(())
    }

    /// Static equilibrium on rails at rest at the given positions (no layer between).
    fn solve_static_on(
        &mut self,
        contact: &WheelsetContact,
        inputs: &[TrackInput],
        t: f64,
        tolerance: f64,
    ) -> Result<(), CarStepError> {
        let m = &self.model;
        let v = CarVector::zeros();
        let mut tracks = [TrackKinematics::default(); WHEELSETS];
        for w in 0..WHEELSETS {
            // Rates are ignored: the static problem is the quasi-static one at time t.
            tracks[w] = TrackKinematics {
                vy: 0.0,
                vz: 0.0,
                wx: 0.0,
                ..inputs[w].at(t)
            };
        }
        let straight = match self.straight {
            Some(q) => q,
            None => {
                // Nominal guess: wheelsets on the rails with their static compression.
                let mut q = CarVector::zeros();
                for w in 0..WHEELSETS {
                    q[wheelset(w) + wheelset::Z] = contact.static_dz();
                }
                let flat = [TrackKinematics::default(); WHEELSETS];
                let (q, _) = relax(m, contact, &flat, q, tolerance)?;
                self.straight = Some(q);
                q
            }
        };
        let guess = follow_track(&m.geometry, &straight, &tracks);
        let (q, e) = match relax(m, contact, &tracks, guess, tolerance) {
            Ok(done) => done,
            // Rough track (per-wheelset offsets over the contact-point jumps): let the damped
            // dynamics find the basin, then continue from where they settled.
            Err(first) => {
                let settled = self
                    .settle(contact, &tracks, guess, t)
                    .map_err(|_| first.clone())?;
                relax(m, contact, &tracks, settled, tolerance).map_err(|_| first)?
            }
        };
        let mut contact_input = [WheelsetRelativeState::default(); WHEELSETS];
        for (w, ci) in contact_input.iter_mut().enumerate() {
            *ci = relative_state(&q, &v, w, &tracks[w], 0.0);
        }
        // `e.lags` is the lag the final forces were evaluated with (kept for bitwise recomputation);
        // the next step lags on `forces[w].normal`, consistent with it to the fixed-point iteration.
        let residual = m.gravity + e.fc - m.stiffness * q;
        let a = residual.component_div(&m.mass);
        let mut dashpot = [0.0; ANTI_YAW_PER_CAR];
        for (d, ay) in dashpot.iter_mut().zip(m.anti_yaw.iter()) {
            // Relaxed: dashpot elongation equals the element elongation, no force.
            *d = ay.elongation.dot(&q);
        }
        self.state = CarState {
            q,
            v,
            a,
            dashpot,
            contact_force: e.fc,
            contact: e.forces,
            contact_input,
            contact_lag: e.lags,
            layer: self.state.layer,
            jacobian: None,
        };
        self.invalidate_jacobian();
        Ok(())
    }
}

/// Dynamic relaxation (fallback of the static solve): the car's own HHT-α steps (1 ms, the run's
/// speed, so the creep forces damp the wheelsets) against the held track, with extra absolute
/// mass-proportional damping 2 ζ ω M (ζ = 1 at ω = 2π · 0.5 Hz, below the carbody's sway modes),
/// for at most `SETTLE_TIME` s or until the car is at rest. Damping does not move the fixed points.
const SETTLE_TIME: f64 = 30.0;
const SETTLE_STEP: f64 = 1.0e-3;

impl Car {
    fn settle(
        &self,
        contact: &WheelsetContact,
        tracks: &[TrackKinematics; WHEELSETS],
        guess: CarVector,
        t: f64,
    ) -> Result<CarVector, CarStepError> {
        let mut car = self.clone();
        // The tracks given are the rails themselves (a layer is settled by `solve_static`).
        car.layer = None;
        car.model.damping += CarMatrix::from_diagonal(&(car.model.mass * (2.0 * 2.0 * PI * 0.5)));
        let held: [TrackInput; WHEELSETS] = std::array::from_fn(|w| TrackInput {
            value: tracks[w],
            slope: TrackKinematics::default(),
            t_ref: t,
        });
        car.state.contact = [WheelsetForces::default(); WHEELSETS];
        for f in car.state.contact.iter_mut() {
            f.normal = contact.static_normal();
        }
        for (d, ay) in car.state.dashpot.iter_mut().zip(car.model.anti_yaw.iter()) {
            *d = ay.elongation.dot(&guess);
        }
        car.set_motion(contact, &held, t, guess, CarVector::zeros())?;
        let st = crate::integrator::Hht::new(-1.0 / 3.0)
            .expect("alpha in range")
            .step(SETTLE_STEP);
        let newton = super::car::NewtonControl {
            tolerance: 1e-10,
            max_iterations: 25,
            jacobian: super::car::JacobianUpdate::EveryStep,
        };
        let steps = (SETTLE_TIME / SETTLE_STEP) as usize;
        for i in 0..steps {
            car.step(contact, &held, t, &st, &newton)?;
            if i % 100 == 99 && car.state.v.amax() < 1e-7 && car.state.a.amax() < 1e-5 {
                break;
            }
        }
        Ok(car.state.q)
    }
}

#[cfg(test)]
mod tests {
    use super::super::car::tests::{fixture, held};
    use super::super::track_layer::TrackLayer;
    use super::*;
    use crate::multibody::layout::{BodyId, CAR_DOFS};

    /// A fresh car (no reference equilibrium yet) with the fixture's model.
    fn fresh(model: CarMatrices) -> Car {
        Car::new("car".into(), model, 0, 0)
    }

    /// Weights of the carbody, one bogie and one wheelset, N.
    fn weights() -> (f64, f64, f64) {
        let f = fixture();
        let g = f.config.gravity_m_per_s2;
        let t = &f.car_type;
        (
            t.carbody.mass_kg * g,
            t.bogie.mass_kg * g,
            t.wheelset.mass_kg * g,
        )
    }

    fn close(got: f64, want: f64, tol: f64, what: &str) {
        assert!(
            (got - want).abs() <= tol,
            "{what}: {got} vs {want} (tolerance {tol})"
        );
    }

    /// A track on the line y = y0 + s x (yaw s at every wheelset) and lifted by z0: every body
    /// follows the line at its centre of gravity (Δy = y0 + s x_G, Δθz = s, Δz = z0), which is a
    /// rigid motion of the car, so it strains no spring (K Δq = 0, anti-yaw springs included).
    #[test]
    fn a_straight_line_moves_the_car_rigidly() {
        let f = fixture();
        let geom = &f.car.model.geometry;
        let (y0, s, z0) = (2e-3, 1e-4, -3e-3);
        let tracks: [TrackKinematics; WHEELSETS] = std::array::from_fn(|w| TrackKinematics {
            y: y0 + s * geom.wheelset_x(w),
            z: z0,
            rz: s,
            ..TrackKinematics::default()
        });
        let q_ref = f.car.state.q;
        let dq = follow_track(geom, &q_ref, &tracks) - q_ref;
        let bodies = [
            (CARBODY, BodyId::Carbody),
            (bogie(0), BodyId::Bogie(0)),
            (bogie(1), BodyId::Bogie(1)),
        ];
        for (o, id) in bodies {
            let x = geom.cg(id)[0];
            close(dq[o + body::Y], y0 + s * x, 1e-17, "body Δy");
            close(dq[o + body::Z], z0, 1e-17, "body Δz");
            close(dq[o + body::RZ], s, 1e-17, "body Δθz");
            close(dq[o + body::RX], 0.0, 0.0, "body Δθx");
            close(dq[o + body::RY], 0.0, 0.0, "body Δθy");
        }
        for w in 0..WHEELSETS {
            let o = wheelset(w);
            close(dq[o + wheelset::Y], y0 + s * geom.wheelset_x(w), 0.0, "Δy");
            close(dq[o + wheelset::Z], z0, 0.0, "Δz");
            close(dq[o + wheelset::RZ], s, 0.0, "Δθz");
        }
        let k = f.car.model.stiffness_with_locked_anti_yaw();
        let strain = (k * dq).amax();
        assert!(
            strain < 1e-9 * k.amax() * dq.amax(),
            "rigid motion strains the springs: {strain} N"
        );
    }

    /// A vertical line z = z0 + s x pitches every body by Δθy = −s (uz = z − θy x, `PointMap`)
    /// about its own centre of gravity on the line, and per-wheelset track roll is averaged over
    /// the wheelsets a body stands on (bogie: its two; carbody: the mean of its bogies).
    #[test]
    fn a_vertical_grade_pitches_and_a_twist_rolls_by_the_mean() {
        let f = fixture();
        let geom = &f.car.model.geometry;
        let (z0, s) = (1e-3, -2e-4);
        let roll = [1e-4, 3e-4, -2e-4, 6e-4];
        let tracks: [TrackKinematics; WHEELSETS] = std::array::from_fn(|w| TrackKinematics {
            z: z0 + s * geom.wheelset_x(w),
            rx: roll[w],
            ..TrackKinematics::default()
        });
        let q_ref = CarVector::zeros();
        let dq = follow_track(geom, &q_ref, &tracks);
        for b in 0..BOGIES {
            let o = bogie(b);
            close(dq[o + body::Z], z0 + s * geom.bogie_x(b), 1e-18, "bogie Δz");
            close(dq[o + body::RY], -s, 1e-15, "bogie Δθy");
            let mean = 0.5 * (roll[2 * b] + roll[2 * b + 1]);
            close(dq[o + body::RX], mean, 1e-19, "bogie Δθx");
        }
        close(dq[CARBODY + body::Z], z0, 1e-18, "carbody Δz");
        close(dq[CARBODY + body::RY], -s, 1e-15, "carbody Δθy");
        let mean = 0.25 * roll.iter().sum::<f64>();
        close(dq[CARBODY + body::RX], mean, 1e-19, "carbody Δθx");
        for (w, r) in roll.iter().enumerate() {
            close(dq[wheelset(w) + wheelset::RX], *r, 0.0, "wheelset Δθx");
        }
        // Nothing lateral.
        for o in [CARBODY, bogie(0), bogie(1)] {
            close(dq[o + body::Y], 0.0, 0.0, "Δy");
            close(dq[o + body::RZ], 0.0, 0.0, "Δθz");
        }
    }

    /// Statics of the symmetric car on the straight track: the contact forces carry the weight
    /// (ΣF_z = (m_c + 2 m_b + 4 m_w) g), each wheel a quarter of an axle's share by mirror and
    /// fore-aft symmetry (Q = W/8), no lateral force; the springs carry the preload of linear
    /// springs, secondary compression W_c / (4 k2z) and primary (W_c/2 + W_b) / (4 k1z); the car is
    /// at rest (a = 0) with the anti-yaw dashpots relaxed.
    #[test]
    fn straight_track_loads_and_preloads_follow_from_statics() {
        let f = fixture();
        let (wc, wb, ww) = weights();
        let weight = wc + 2.0 * wb + 4.0 * ww;
        let st = &f.car.state;
        let sum: f64 = st.contact.iter().map(|c| c.fz).sum();
        close(sum, weight, 1e-9 * weight, "ΣF_z");
        for (w, c) in st.contact.iter().enumerate() {
            for (side, wheel) in c.wheels.iter().enumerate() {
                let what = format!("wheelset {w} wheel {side} Q");
                close(wheel.q_force, weight / 8.0, 1e-9 * weight, &what);
            }
            close(c.fy, 0.0, 1e-9 * weight, "wheelset F_y");
            close(c.on_track.fz, -c.fz, 1e-9 * weight, "load on the track");
        }
        let q = &st.q;
        let (k1z, k2z) = (
            f.car_type.primary.stiffness_n_per_m[2],
            f.car_type.secondary.stiffness_n_per_m[2],
        );
        for b in 0..BOGIES {
            let secondary = q[CARBODY + body::Z] - q[bogie(b) + body::Z];
            close(secondary, -wc / (4.0 * k2z), 1e-9, "secondary deflection");
            let under = 0.5 * (q[wheelset(2 * b) + 1] + q[wheelset(2 * b + 1) + 1]);
            let primary = q[bogie(b) + body::Z] - under;
            close(
                primary,
                -(0.5 * wc + wb) / (4.0 * k1z),
                1e-9,
                "primary deflection",
            );
        }
        let m = &f.car.model;
        let a_scale = weight / m.mass.min();
        assert!(st.a.amax() < 1e-9 * a_scale, "a = {}", st.a.amax());
        for (d, ay) in st.dashpot.iter().zip(m.anti_yaw.iter()) {
            assert_eq!(*d, ay.elongation.dot(q), "anti-yaw dashpot relaxed");
        }
    }

    /// Lever rule: a carbody weight acting at x = e ahead of the car's centre is statically
    /// equivalent to the weight at the centre plus the moment e W_c about +y (the generalised
    /// force on θy of a vertical force F_z at x is −x F_z). The front bogie then carries
    /// W_c (a_c + e) / (2 a_c), the rear one W_c (a_c − e) / (2 a_c), shared equally by the two
    /// wheelsets of each bogie; the total stays the weight.
    ///
    /// The car here has no longitudinal secondary stiffness. With it, the carbody's pitch strains
    /// the longitudinal secondary springs (the pivots sit below the carbody's centre of gravity),
    /// and as x is not a degree of freedom (paper A2, A4) nothing lets the carbody slide to relieve
    /// them: their moment takes about 1 % of the shift off the front bogie of the shipped car.
    #[test]
    fn an_offset_carbody_weight_shifts_the_axle_loads_by_the_lever_rule() {
        let f = fixture();
        let (wc, wb, ww) = weights();
        let mut t = f.car_type.clone();
        t.secondary.stiffness_n_per_m[0] = 0.0;
        let centred = CarMatrices::new(&t, f.config.gravity_m_per_s2);
        let mut offset = centred.clone();
        let e = 0.5;
        offset.gravity[CARBODY + body::RY] += e * wc;
        let mut cars = [fresh(centred), fresh(offset)];
        for car in cars.iter_mut() {
            car.solve_static(&f.contact, &held(), 0.0, 1e-12).unwrap();
        }
        let ac = t.bogie_pivot_spacing_m / 2.0;
        let bogie_share = [wc * (ac + e) / (2.0 * ac), wc * (ac - e) / (2.0 * ac)];
        let weight = wc + 2.0 * wb + 4.0 * ww;
        let sum: f64 = cars[1].state.contact.iter().map(|c| c.fz).sum();
        close(sum, weight, 1e-9 * weight, "ΣF_z");
        for w in 0..WHEELSETS {
            let expected = 0.5 * (bogie_share[w / 2] + wb) + ww;
            let got = cars[1].state.contact[w].fz;
            close(
                got,
                expected,
                1e-9 * expected,
                &format!("wheelset {w} load"),
            );
            // The shift itself, against the centred car: ± W_c e / (4 a_c).
            let shift = got - cars[0].state.contact[w].fz;
            let lever = if w < 2 { 1.0 } else { -1.0 } * wc * e / (4.0 * ac);
            close(
                shift,
                lever,
                1e-6 * lever.abs(),
                &format!("wheelset {w} shift"),
            );
        }
    }

    /// With a track layer the rails settle under the wheelset loads by the series compliance of
    /// pad and ballast, P (1/k_p + 1/k_b) with P = −W/4 per wheelset (springs in series), and the
    /// car sits on them exactly as on rigid rails: every body lowered by that settlement, nothing
    /// else changed; the base carries the weight.
    #[test]
    fn a_track_layer_lowers_the_car_by_its_series_compliance() {
        let f = fixture();
        let layer = TrackLayer::new(f.config.track_layer.as_ref().unwrap());
        let mut car = fresh(f.car.model.clone());
        car.layer = Some(layer);
        car.solve_static(&f.contact, &held(), 0.0, 1e-12).unwrap();
        let (wc, wb, ww) = weights();
        let weight = wc + 2.0 * wb + 4.0 * ww;
        let settlement = -0.25 * weight * (1.0 / layer.pad_k[1] + 1.0 / layer.ballast_k[1]);
        assert!(settlement < -1e-4, "settlement {settlement} m");
        let dq = car.state.q - f.car.state.q;
        let z_dofs: Vec<usize> = [CARBODY, bogie(0), bogie(1)]
            .iter()
            .map(|o| o + body::Z)
            .chain((0..WHEELSETS).map(|w| wheelset(w) + wheelset::Z))
            .collect();
        for i in 0..CAR_DOFS {
            let want = if z_dofs.contains(&i) { settlement } else { 0.0 };
            close(dq[i], want, 1e-8 * settlement.abs(), &format!("dof {i}"));
        }
        let base = TrackKinematics::default();
        let mut carried = 0.0;
        for w in 0..WHEELSETS {
            close(
                car.state.layer[w].u[1],
                settlement,
                1e-8 * settlement.abs(),
                "rail z",
            );
            carried += car.base_load(w, &base).fz;
        }
        close(carried, -weight, 1e-9 * weight, "load on the base");
    }
}
