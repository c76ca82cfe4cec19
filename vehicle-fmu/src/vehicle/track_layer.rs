//! The track under one wheelset: rail on pads, sleeper (with the participating ballast) on the
//! ballast bed, the bridge's track kinematics as the base — the usual three-layer vehicle–track
//! model (Zhai, Wang & Cai 2009, Vehicle System Dynamics 47(11) 1349–1376, §2.2) lumped to one
//! rigid body per layer that travels with its wheelset.
//!
//! Each layer body moves laterally (y), vertically (z) and in roll (θx) at the track reference point
//! of the interface (centreline, rail-head level; docs/interface.md). Degrees of freedom, absolute
//! like the bridge's track kinematics: u = [y_r, z_r, θx_r, y_s, z_s, θx_s] (rail, sleeper).
//! Per direction d the equations are the two-mass chain
//!   m_r ü_r + k_p (u_r − u_s) + c_p (u̇_r − u̇_s) = P_d
//!   m_s ü_s + k_p (u_s − u_r) + c_p (u̇_s − u̇_r) + k_b (u_s − u_b) + c_b (u̇_s − u̇_b) = 0
//! with P the wheelset's load on the track (the contact resultant reduced to the reference point)
//! and u_b the base. The force handed to the bridge is the ballast force on the base,
//! k_b (u_s − u_b) + c_b (u̇_s − u̇_b): in a static state it equals P exactly.
//!
//! Lateral, vertical and roll are uncoupled: the layers are point bodies at the reference point
//! (the heights of pad and ballast below the rail head are not modelled), so a static load reaches
//! the bridge unchanged in all three components. Roll inertia and stiffness follow from two rail
//! seats at ±b: I = 2 m b², k_θ = 2 k_z b². Gravity does not act on the layer masses: the bridge
//! carries the track's weight as its own dead load and the layer coordinates are measured from the
//! track's self-weight equilibrium.

use super::track::TrackKinematics;
use crate::contact::TrackLoad;
use crate::train::TrackLayerConfig;
use nalgebra::{SMatrix, SVector};

/// Degrees of freedom of the layer under one wheelset.
pub const LAYER_DOFS: usize = 6;
/// Directions of each layer body: y, z, θx.
const DIRS: usize = 3;

pub type LayerVector = SVector<f64, LAYER_DOFS>;
pub type LayerMatrix = SMatrix<f64, LAYER_DOFS, LAYER_DOFS>;

/// Motion of the layer under one wheelset (plain data, part of the car's state).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct LayerState {
    /// Displacements [y_r, z_r, θx_r, y_s, z_s, θx_s], m / rad.
    pub u: LayerVector,
    /// Velocities, m/s / rad/s.
    pub v: LayerVector,
    /// Accelerations, m/s² / rad/s².
    pub a: LayerVector,
}

/// The linear model of the layer under one wheelset.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrackLayer {
    /// Diagonal mass matrix, kg / kg·m².
    pub mass: LayerVector,
    /// Pad stiffness and damping per direction (y, z, θx) for both rails, N/m, N·m/rad, N·s/m, N·m·s/rad.
    pub pad_k: [f64; DIRS],
    pub pad_c: [f64; DIRS],
    /// Ballast stiffness and damping per direction for both rail seats.
    pub ballast_k: [f64; DIRS],
    pub ballast_c: [f64; DIRS],
}

impl TrackLayer {
    /// The layer of a train file's `track_layer` (values per wheel, i.e. per rail).
    pub fn new(c: &TrackLayerConfig) -> Self {
        let (br, bs) = (c.rail_semi_spacing_m, c.support_semi_spacing_m);
        let (mr, ms) = (2.0 * c.rail_mass_kg, 2.0 * c.sleeper_mass_kg);
        let per_dir = |v: [f64; 2], b: f64| [2.0 * v[0], 2.0 * v[1], 2.0 * v[1] * b * b];
        Self {
            mass: LayerVector::from([mr, mr, mr * br * br, ms, ms, ms * bs * bs]),
            pad_k: per_dir(c.pad_stiffness_n_per_m, br),
            pad_c: per_dir(c.pad_damping_ns_per_m, br),
            ballast_k: per_dir(c.ballast_stiffness_n_per_m, bs),
            ballast_c: per_dir(c.ballast_damping_ns_per_m, bs),
        }
    }

    /// Stiffness matrix K_L (base fixed), N/m etc.
    pub fn stiffness(&self) -> LayerMatrix {
        chain(&self.pad_k, &self.ballast_k)
    }

    /// Damping matrix C_L (base fixed), N·s/m etc.
    pub fn damping(&self) -> LayerMatrix {
        chain(&self.pad_c, &self.ballast_c)
    }

    /// The rail's kinematics as the wheel sees them: lateral, vertical and roll of the rail body,
    /// the base's yaw (the layer has no yaw).
    #[inline]
    pub fn rail_kinematics(base: &TrackKinematics, s: &LayerState) -> TrackKinematics {
        TrackKinematics {
            y: s.u[0],
            z: s.u[1],
            rx: s.u[2],
            rz: base.rz,
            vy: s.v[0],
            vz: s.v[1],
            wx: s.v[2],
        }
    }

    /// The displacement that carries both layer bodies along with the base from `from` to `to`,
    /// leaving pad and ballast as deformed as they were (y, z, θx of rail and sleeper).
    #[inline]
    pub fn base_shift(from: &TrackKinematics, to: &TrackKinematics) -> LayerVector {
        let d = [to.y - from.y, to.z - from.z, to.rx - from.rx];
        LayerVector::from([d[0], d[1], d[2], d[0], d[1], d[2]])
    }

    /// Internal force f_L = K_L u + C_L u̇ − (base terms) − [P; 0]: the layer's equation of motion is
    /// M_L ü + f_L = 0.
    #[inline]
    pub fn internal_force(
        &self,
        u: &LayerVector,
        v: &LayerVector,
        base: &TrackKinematics,
        load: &TrackLoad,
    ) -> LayerVector {
        let ub = [base.y, base.z, base.rx];
        let vb = [base.vy, base.vz, base.wx];
        let p = [load.fy, load.fz, load.mx];
        let mut f = LayerVector::zeros();
        for d in 0..DIRS {
            let pad = self.pad_k[d] * (u[d] - u[DIRS + d]) + self.pad_c[d] * (v[d] - v[DIRS + d]);
            let ballast = self.ballast_k[d] * (u[DIRS + d] - ub[d])
                + self.ballast_c[d] * (v[DIRS + d] - vb[d]);
            f[d] = pad - p[d];
            f[DIRS + d] = -pad + ballast;
        }
        f
    }

    /// Load of the layer on the base (the bridge): the ballast force, N, N, N·m.
    #[inline]
    pub fn base_load(&self, s: &LayerState, base: &TrackKinematics) -> TrackLoad {
        let ub = [base.y, base.z, base.rx];
        let vb = [base.vy, base.vz, base.wx];
        let f = |d: usize| {
            self.ballast_k[d] * (s.u[DIRS + d] - ub[d])
                + self.ballast_c[d] * (s.v[DIRS + d] - vb[d])
        };
        TrackLoad {
            fy: f(0),
            fz: f(1),
            mx: f(2),
        }
    }

    /// Static state under the load P on the base at rest: u_s = u_b + P/k_b, u_r = u_s + P/k_p.
    pub fn static_state(&self, base: &TrackKinematics, load: &TrackLoad) -> LayerState {
        let ub = [base.y, base.z, base.rx];
        let p = [load.fy, load.fz, load.mx];
        let mut u = LayerVector::zeros();
        for d in 0..DIRS {
            u[DIRS + d] = ub[d] + p[d] / self.ballast_k[d];
            u[d] = u[DIRS + d] + p[d] / self.pad_k[d];
        }
        LayerState {
            u,
            v: LayerVector::zeros(),
            a: LayerVector::zeros(),
        }
    }
}

/// Two springs per direction in a chain rail–sleeper–base: [[k_p, −k_p], [−k_p, k_p + k_b]].
fn chain(pad: &[f64; DIRS], ballast: &[f64; DIRS]) -> LayerMatrix {
    let mut m = LayerMatrix::zeros();
    for d in 0..DIRS {
        m[(d, d)] = pad[d];
        m[(d, DIRS + d)] = -pad[d];
        m[(DIRS + d, d)] = -pad[d];
        m[(DIRS + d, DIRS + d)] = pad[d] + ballast[d];
    }
    m
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::multibody::modal::natural_modes;
    use nalgebra::DMatrix;

    fn config() -> TrackLayerConfig {
        TrackLayerConfig {
            rail_mass_kg: 90.0,
            pad_stiffness_n_per_m: [7.0e7, 1.9e8],
            pad_damping_ns_per_m: [1.2e5, 1.2e5],
            sleeper_mass_kg: 1000.0,
            ballast_stiffness_n_per_m: [1.2e8, 1.9e8],
            ballast_damping_ns_per_m: [1.5e5, 2.0e5],
            rail_semi_spacing_m: 0.75,
            support_semi_spacing_m: 0.9,
        }
    }

    fn base(y: f64, z: f64, rx: f64) -> TrackKinematics {
        TrackKinematics {
            y,
            z,
            rx,
            ..TrackKinematics::default()
        }
    }

    /// A wheelset's load on the track: lateral, vertical (downward) and roll, N and N·m.
    fn wheel_load() -> TrackLoad {
        TrackLoad {
            fy: 2.0e4,
            fz: -1.6e5,
            mx: 3.0e3,
        }
    }

    /// Springs in series: a static load P deflects the rail by P (1/k_p + 1/k_b) relative to the
    /// base, in each direction, and the base then carries exactly P.
    #[test]
    fn static_deflection_is_the_series_compliance_and_the_base_carries_the_load() {
        let layer = TrackLayer::new(&config());
        let base = base(1e-3, -2e-3, 1e-4);
        let load = wheel_load();
        let s = layer.static_state(&base, &load);
        let expect = |p: f64, d: usize| p * (1.0 / layer.pad_k[d] + 1.0 / layer.ballast_k[d]);
        assert!((s.u[0] - base.y - expect(load.fy, 0)).abs() < 1e-15);
        assert!((s.u[1] - base.z - expect(load.fz, 1)).abs() < 1e-15);
        assert!((s.u[2] - base.rx - expect(load.mx, 2)).abs() < 1e-17);
        // Vertical: 2 rails of 1.9e8 N/m pads on 2 seats of 1.9e8 N/m ballast → 1.9e8 N/m in all.
        assert!((expect(load.fz, 1) - load.fz / 1.9e8).abs() < 1e-15);
        let f = layer.internal_force(&s.u, &s.v, &base, &load);
        assert!(f.amax() < 1e-9, "static state is in equilibrium: {f}");
        let b = layer.base_load(&s, &base);
        for (got, want) in [(b.fy, load.fy), (b.fz, load.fz), (b.mx, load.mx)] {
            assert!((got - want).abs() < 1e-9 * want.abs(), "{got} vs {want}");
        }
    }

    /// Carried along with its base, a statically loaded layer stays in equilibrium with the same
    /// load on the base: the shift deforms neither pad nor ballast.
    #[test]
    fn base_shift_keeps_pad_and_ballast_deformation() {
        let layer = TrackLayer::new(&config());
        let from = base(1e-3, -2e-3, 1e-4);
        let to = base(1.2e-3, -2.5e-3, -3e-5);
        let load = wheel_load();
        let mut s = layer.static_state(&from, &load);
        s.u += TrackLayer::base_shift(&from, &to);
        let f = layer.internal_force(&s.u, &s.v, &to, &load);
        assert!(
            f.amax() < 1e-8,
            "shifted static state is in equilibrium: {f}"
        );
        let moved = layer.static_state(&to, &load);
        assert!((s.u - moved.u).amax() < 1e-15, "{} vs {}", s.u, moved.u);
    }

    /// The vertical chain on a fixed base has the two-mass natural frequencies of
    /// det(K − ω² M) = 0 with K = [[k_p, −k_p], [−k_p, k_p + k_b]], M = diag(m_r, m_s) (closed form of
    /// the 2-DOF chain); the assembled 6-DOF matrices must contain both.
    #[test]
    fn vertical_frequencies_match_the_two_mass_chain() {
        let c = config();
        let layer = TrackLayer::new(&c);
        let modes = natural_modes(
            layer.mass.as_slice(),
            &DMatrix::from_fn(LAYER_DOFS, LAYER_DOFS, |i, j| layer.stiffness()[(i, j)]),
        );
        let (mr, ms) = (2.0 * c.rail_mass_kg, 2.0 * c.sleeper_mass_kg);
        let (kp, kb) = (
            2.0 * c.pad_stiffness_n_per_m[1],
            2.0 * c.ballast_stiffness_n_per_m[1],
        );
        // ω⁴ m_r m_s − ω² (k_p m_s + (k_p + k_b) m_r) + k_p k_b = 0.
        let (a, b, cc) = (mr * ms, -(kp * ms + (kp + kb) * mr), kp * kb);
        let disc = (b * b - 4.0 * a * cc).sqrt();
        for w2 in [(-b - disc) / (2.0 * a), (-b + disc) / (2.0 * a)] {
            let f = w2.sqrt() / std::f64::consts::TAU;
            let closest = modes
                .iter()
                .map(|m| (m.frequency_hz - f).abs() / f)
                .fold(f64::INFINITY, f64::min);
            assert!(closest < 1e-10, "{f} Hz missing (closest rel. {closest})");
        }
    }
}
