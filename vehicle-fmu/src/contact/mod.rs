//! Wheel–rail contact (paper §2.5): profiles, the geometric problem tabulated against the lateral
//! shift Δy, Hertz normal problem, creepages (eq. 5), tangential forces by Kalker's linear theory,
//! FASTSIM or a precomputed table, and the wheelset forces of eq. 8 with lagged normal forces.
//!
//! Axes (`docs/interface.md`): x along the track, y lateral to the left, z up. "Left" wheel = +y side.
//! The paper's wheel A is the wheel at y = −d_W (right) and B at +d_W (left): that is what eq. 5a,
//! 8c and 8d imply with these axes (see `wheelset.rs` for the derivation and the one sign of eq. 5b
//! that disagrees).
//!
//! Usable alone: [`WheelsetContact::ice3_default`] builds S1002 on UIC60 1:40 and
//! [`WheelsetContact::forces`] is the per-step, allocation-free call.

pub mod conicity;
pub mod creepage;
pub mod elliptic;
pub mod error;
pub mod fastsim;
pub mod flange_root;
pub mod geometry;
pub mod hertz;
pub mod kalker;
pub mod profile;
pub mod s1002;
pub mod uic60;
pub mod usetab;
pub mod wheelset;

pub use error::ContactError;
pub use geometry::{ContactPoint, GeometryTable, TrackLayout, WheelsetGeometry};
pub use profile::Profile;
pub use wheelset::WheelsetContact;

/// Which wheel of a wheelset.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Side {
    /// +y side (index 0 in all `[f64; 2]` arrays); the paper's wheel B.
    Left,
    /// −y side (index 1); the paper's wheel A.
    Right,
}

impl Side {
    /// Both sides in array order `[Left, Right]`.
    pub const BOTH: [Side; 2] = [Side::Left, Side::Right];
    /// +1 for left, −1 for right: the sign of the side's lateral coordinate.
    pub fn sign(self) -> f64 {
        match self {
            Side::Left => 1.0,
            Side::Right => -1.0,
        }
    }
    /// Array index: 0 left, 1 right.
    pub fn index(self) -> usize {
        match self {
            Side::Left => 0,
            Side::Right => 1,
        }
    }
}

impl std::fmt::Display for Side {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Side::Left => "left",
            Side::Right => "right",
        })
    }
}

/// Wheelset state relative to the track at the wheelset's position (paper eq. 3: wheelset minus track).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct WheelsetRelativeState {
    /// Δy_W, lateral shift (m), + = wheelset moved to +y (left) relative to the track.
    pub dy: f64,
    /// Δz_W, vertical displacement (m) of the wheelset centre relative to the track, measured from the
    /// nominal position (centred wheelset resting on undeformed rails, no load). Compression of the
    /// contacts makes Δz < Δẑ(Δy).
    pub dz: f64,
    /// Δθ_x,W, roll (rad), right-handed about +x (+ = left wheel up).
    pub drx: f64,
    /// Δθ_z,W, yaw (rad), right-handed about +z. Not used by the forces (A11), kept for completeness.
    pub drz: f64,
    /// Rates (m/s, rad/s) of the four relative displacements, as total derivatives following the wheelset.
    pub dy_dot: f64,
    pub dz_dot: f64,
    pub drx_dot: f64,
    pub drz_dot: f64,
}

/// Tangential (creep force) model, selectable per run (paper §2.5.3).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(tag = "kind", rename_all = "lowercase")]
pub enum TangentialMethod {
    /// Kalker's linear theory (Kalker 1990 table E.3 coefficients), saturated nowhere: use only for
    /// small creepages (comparison with the paper's refs [7–9]).
    Linear,
    /// Kalker's FASTSIM (Kalker 1982) with `grid` strips × `grid` elements per strip.
    Fastsim { grid: usize },
    /// USETAB-like precomputed table generated from FASTSIM at construction, interpolated (fast).
    Table,
}

/// Traction bound used by FASTSIM (Kalker 1982 uses the elliptic Hertz pressure).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum TractionBound {
    /// μ p(x, y) with the Hertzian (semi-ellipsoidal) pressure.
    Elliptic,
    /// μ p(x, y) with the parabolic pressure FASTSIM's own flexibility model implies (Kalker 1982).
    Parabolic,
}

/// How the normal forces follow from the relative displacements (paper §2.5.4).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum NormalLaw {
    /// Paper eq. 7: F_z = k_z (Δẑ − Δz)^{3/2}, M_x = k_θ (Δθ̂ − Δθ)^{3/2} (signed power for the
    /// moment), then N_left, N_right from eq. 8b, 8c.
    PaperEq7,
    /// One Hertz spring per wheel: N_k = K_H,k(Δy) δ_k^{3/2}, δ_k the normal approach at wheel k
    /// from Δz and Δθ. Same vertical law as eq. 7a, but with a non-zero roll stiffness at Δθ = Δθ̂.
    PerWheelHertz,
}

/// Settings of the contact model. All SI. Missing JSON fields take the `Default` values.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ContactSettings {
    /// Vehicle speed v (m/s), > 0 (creepages divide by it, eq. 5).
    pub speed: f64,
    /// Coulomb friction coefficient μ (–).
    pub mu: f64,
    /// Shear modulus G of wheel and rail steel (Pa).
    pub shear_modulus: f64,
    /// Poisson's ratio ν (–), 0 ≤ ν < 0.5.
    pub poisson: f64,
    /// Tangential method.
    pub method: TangentialMethod,
    /// Traction bound for FASTSIM and for the table's generation.
    pub traction_bound: TractionBound,
    /// Normal law.
    pub normal_law: NormalLaw,
    /// Static vertical wheel load Q0 (N) at Δy = 0: sets k_z, k_θ (paper §2.5.4) and the first
    /// step's lagged normal forces.
    pub static_wheel_load: f64,
    /// Nominal rolling radius r0 (m) (0.46 m ICE 3).
    pub nominal_radius: f64,
    /// Half range of the geometry table (m): Δy ∈ [−dy_max, dy_max].
    pub dy_max: f64,
    /// Step of the geometry table (m).
    pub dy_step: f64,
    /// Add the yaw-angle term −Δθz cos γ to the lateral creepage (classical kinematic coupling; the
    /// paper's eq. 5b omits it, so default false).
    pub yaw_angle_creepage: bool,
    /// Viscous damping of each wheel's normal contact, N·s/m, acting on the rate of the normal
    /// approach (PerWheelHertz law only). Stands for the rail pad and track damping the rigid
    /// rail of A7–A8 leaves out; 0 = pure Hertz spring.
    pub normal_damping: f64,
    /// Virtual penetration of the quasi-elastic contact point, as a fraction ε (–) of the static
    /// Hertz approach δ0 = (Q0/K_H)^{2/3} of the centred wheelset: the contact quantities are averaged
    /// over the profile strip within ε·δ0 of the rail (`GeometrySolver::solve_quasi_elastic`;
    /// Kik & Piotrowski's ε = 0.55). 0 = the rigid single contact point of paper A9–A10.
    pub virtual_penetration_factor: f64,
}

impl Default for ContactSettings {
    /// ICE 3 at 350 km/h on dry rail: μ 0.3, G 82 GPa, ν 0.28 (wheel and rail steel), FASTSIM
    /// table, static wheel load 15.5 t / 2 · g, r0 0.46 m, table ±15 mm every 0.05 mm.
    fn default() -> Self {
        Self {
            speed: 350.0 / 3.6,
            mu: 0.3,
            shear_modulus: 82.0e9,
            poisson: 0.28,
            method: TangentialMethod::Table,
            traction_bound: TractionBound::Elliptic,
            normal_law: NormalLaw::PaperEq7,
            static_wheel_load: 15_500.0 * 9.81 / 2.0,
            nominal_radius: 0.46,
            dy_max: 0.015,
            dy_step: 0.000_05,
            yaw_angle_creepage: false,
            normal_damping: 0.0,
            virtual_penetration_factor: 0.0,
        }
    }
}

/// Contact state and forces of one wheel.
#[derive(Debug, Clone, Copy, Default, PartialEq, serde::Serialize)]
pub struct WheelForces {
    /// Normal force N (N) from the rail on the wheel, this step's value (eq. 7 + 8b/8c).
    pub normal: f64,
    /// Normal force (N) used for the tangential problem (the lagged value, paper §2.5.4).
    pub normal_used: f64,
    /// Creepages (eq. 5): longitudinal ξ (–), lateral η (–), spin φ (1/m).
    pub creep_x: f64,
    pub creep_y: f64,
    pub spin: f64,
    /// Tangential forces on the wheel in the contact frame (N): T_x along +x, T_y along the contact
    /// plane's lateral direction t = (0, cos γ, sin γ); spin moment M_z about the contact normal (N·m).
    pub tx: f64,
    pub ty: f64,
    pub mz: f64,
    /// Contact angle γ (rad), signed: normal on the wheel n = (0, −sin γ, cos γ); left > 0 on the flange.
    pub gamma: f64,
    /// Rolling radius (m).
    pub radius: f64,
    /// Hertz semi-axes (m): a along x, b along t.
    pub a: f64,
    pub b: f64,
    /// Contact point in the track frame (m): lateral y and height z relative to the track centreline at
    /// rail-head level (undeformed track).
    pub y_track: f64,
    pub z_track: f64,
    /// Y (N): lateral force from the rail on the wheel in the track frame (+y), = −N sin γ + T_y cos γ.
    pub y_force: f64,
    /// Q (N): vertical force from the rail on the wheel in the track frame (+z), = N cos γ + T_y sin γ.
    pub q_force: f64,
}

/// Resultant of both wheels' contact forces exerted on the track (`docs/interface.md` sign convention),
/// reduced to the track centreline at rail-head level.
#[derive(Debug, Clone, Copy, Default, PartialEq, serde::Serialize)]
pub struct TrackLoad {
    /// Lateral force on the track (N).
    pub fy: f64,
    /// Vertical force on the track (N); weight gives fz < 0.
    pub fz: f64,
    /// Moment about +x on the track (N·m).
    pub mx: f64,
}

/// Forces and moments on the wheelset at its centre (paper eq. 7, 8) and per wheel.
#[derive(Debug, Clone, Copy, Default, PartialEq, serde::Serialize)]
pub struct WheelsetForces {
    /// Sum of longitudinal tangential forces on the wheelset (N) (not in the paper's eq. 8).
    pub fx: f64,
    /// Eq. 8a, lateral force on the wheelset (N).
    pub fy: f64,
    /// Eq. 7a = 8b, vertical force on the wheelset (N).
    pub fz: f64,
    /// Eq. 7b = 8c, roll moment on the wheelset about its centre (N·m).
    pub mx: f64,
    /// Eq. 8d, yaw moment on the wheelset about its centre (N·m).
    pub mz: f64,
    /// Normal forces [N_left, N_right] (N) of this step: pass them as `prev_normal` next step.
    pub normal: [f64; 2],
    /// Per wheel [left, right].
    pub wheels: [WheelForces; 2],
    /// The same contact forces as loads on the track (for the bridge).
    pub on_track: TrackLoad,
}
