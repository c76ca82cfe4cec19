//! The bridge as the FMU drives it: build from JSON, choose the structure mode, step with
//! wheelset loads linear over the step, read track kinematics and monitor values, save and
//! restore state.

use crate::config::{BridgeConfig, ConfigError};
use crate::contact_point::{
    deck_displacement, nodal_loads, track_kinematics, DeckDisplacement, DofValues, NodalLoads,
    TrackKinematics, WheelsetLoad,
};
use crate::hht::{rayleigh_coefficients, HhtError, HhtIntegrator};
use crate::modal::{lowest_modes, ModalError, Mode};
use crate::model::FeModel;
use crate::superposition::ModalIntegrator;
use std::path::Path;
use std::sync::Arc;

/// How the structure responds.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum StructureMode {
    /// No structural motion (track on rigid ground everywhere).
    Rigid,
    /// Full finite-element model, HHT-α.
    FullFe,
    /// Modal superposition with the chosen modes.
    Modal(ModalSelection),
}

/// Which modes modal superposition keeps.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ModalSelection {
    /// The lowest `n` modes.
    Count(usize),
    /// All modes up to this frequency, Hz.
    CutoffHz(f64),
}

/// Solver settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SolverSettings {
    pub mode: StructureMode,
    /// HHT α ∈ [0, 1/3] (0: trapezoidal rule).
    pub alpha: f64,
    /// Initial step, s (the full-FE factorisation is redone only when the step changes).
    pub step: f64,
    /// Number of wheelsets (sizes the load buffers).
    pub wheelsets: usize,
}

impl Default for SolverSettings {
    fn default() -> Self {
        Self {
            mode: StructureMode::FullFe,
            alpha: 0.05,
            step: 1e-3,
            wheelsets: 32,
        }
    }
}

#[derive(Debug, thiserror::Error)]
pub enum BridgeError {
    #[error(transparent)]
    Config(#[from] ConfigError),
    #[error("modal analysis: {0}")]
    Modal(#[from] ModalError),
    #[error("time integration: {0}")]
    Hht(#[from] HhtError),
    #[error("state of {got} values does not fit this solver ({expected} expected)")]
    State { expected: usize, got: usize },
}

/// A bridge model ready to make solvers.
#[derive(Debug, Clone)]
pub struct Bridge {
    pub config: BridgeConfig,
    pub model: Arc<FeModel>,
    /// Rayleigh coefficients (a₀ in 1/s, a₁ in s).
    pub rayleigh: (f64, f64),
    /// Frequencies the damping is anchored at, Hz.
    pub damping_anchor_hz: [f64; 2],
}

/// The shipped Las Piedras model (resources/las-piedras.json), compiled in.
pub const LAS_PIEDRAS_JSON: &str = include_str!("../resources/las-piedras.json");

/// The shipped three-span test bridge (resources/test-3span.json), compiled in.
pub const TEST_3SPAN_JSON: &str = include_str!("../resources/test-3span.json");

impl Bridge {
    /// The default model: Las Piedras.
    pub fn las_piedras() -> Result<Self, BridgeError> {
        Self::from_config(BridgeConfig::from_json_str(
            LAS_PIEDRAS_JSON,
            "resources/las-piedras.json",
        )?)
    }

    /// Read a JSON bridge description.
    pub fn from_file(path: &Path) -> Result<Self, BridgeError> {
        Self::from_config(BridgeConfig::from_file(path)?)
    }

    /// Build from a checked description: assemble, then anchor Rayleigh damping.
    pub fn from_config(config: BridgeConfig) -> Result<Self, BridgeError> {
        let model = Arc::new(FeModel::build(&config));
        let d = &config.damping;
        let two_pi = 2.0 * std::f64::consts::PI;
        let anchor_hz = match d.frequencies_hz {
            Some(f) => f,
            None => {
                let count = d.modes[0].max(d.modes[1]);
                let modes = lowest_modes(&model, count, 0.0)?;
                [
                    modes[d.modes[0] - 1].frequency_hz(),
                    modes[d.modes[1] - 1].frequency_hz(),
                ]
            }
        };
        let rayleigh = rayleigh_coefficients(d.ratio, two_pi * anchor_hz[0], two_pi * anchor_hz[1]);
        Ok(Self {
            config,
            model,
            rayleigh,
            damping_anchor_hz: anchor_hz,
        })
    }

    /// Lowest `count` modes, classified.
    pub fn modes(&self, count: usize) -> Result<Vec<Mode>, BridgeError> {
        Ok(lowest_modes(&self.model, count, 0.0)?)
    }

    /// Modes for a modal selection.
    pub fn selected_modes(&self, sel: ModalSelection) -> Result<Vec<Mode>, BridgeError> {
        match sel {
            ModalSelection::Count(n) => self.modes(n),
            ModalSelection::CutoffHz(fc) => {
                let n_max = self.model.n_dof();
                let mut n = 20.min(n_max);
                loop {
                    let modes = self.modes(n)?;
                    if modes.last().is_none_or(|m| m.frequency_hz() > fc) || n == n_max {
                        return Ok(modes
                            .into_iter()
                            .filter(|m| m.frequency_hz() <= fc)
                            .collect());
                    }
                    n = (2 * n).min(n_max);
                }
            }
        }
    }

    /// A solver at rest at t = 0.
    pub fn solver(&self, settings: SolverSettings) -> Result<BridgeSolver, BridgeError> {
        let structure = match settings.mode {
            StructureMode::Rigid => Structure::Rigid,
            StructureMode::FullFe => Structure::Full(Box::new(HhtIntegrator::new(
                &self.model.pattern,
                &self.model.k,
                &self.model.m,
                self.rayleigh,
                settings.alpha,
                settings.step,
            )?)),
            StructureMode::Modal(sel) => {
                let modes = self.selected_modes(sel)?;
                Structure::Modal(Box::new(ModalIntegrator::new(
                    &modes,
                    self.rayleigh,
                    settings.alpha,
                )?))
            }
        };
        let n = self.model.n_dof();
        let (f0, f1) = match structure {
            Structure::Full(_) => (vec![0.0; n], vec![0.0; n]),
            _ => (Vec::new(), Vec::new()),
        };
        Ok(BridgeSolver {
            model: Arc::clone(&self.model),
            structure,
            time: 0.0,
            loads0: NodalLoads::with_wheelsets(settings.wheelsets),
            loads1: NodalLoads::with_wheelsets(settings.wheelsets),
            f0,
            f1,
        })
    }
}

enum Structure {
    Rigid,
    Full(Box<HhtIntegrator>),
    Modal(Box<ModalIntegrator>),
}

struct Zero;
impl DofValues for Zero {
    fn disp(&self, _: usize) -> f64 {
        0.0
    }
    fn vel(&self, _: usize) -> f64 {
        0.0
    }
}

struct FullDofs<'a>(&'a HhtIntegrator);
impl DofValues for FullDofs<'_> {
    fn disp(&self, eq: usize) -> f64 {
        self.0.u[eq]
    }
    fn vel(&self, eq: usize) -> f64 {
        self.0.v[eq]
    }
}

/// Plain-data snapshot of a solver (FMU state): time and the integrator's vectors
/// (full FE: u, v, a per equation; modal: q, q̇, q̈ per mode; rigid: empty).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct SolverState {
    /// Time, s.
    pub time: f64,
    /// The step the full FE integrator's K* is factorised for, s (0 for modal and rigid).
    pub factorised_step: f64,
    pub displacement: Vec<f64>,
    pub velocity: Vec<f64>,
    pub acceleration: Vec<f64>,
}

/// Time-stepping bridge.
pub struct BridgeSolver {
    model: Arc<FeModel>,
    structure: Structure,
    time: f64,
    loads0: NodalLoads,
    loads1: NodalLoads,
    f0: Vec<f64>,
    f1: Vec<f64>,
}

impl std::fmt::Debug for BridgeSolver {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("BridgeSolver")
            .field("time", &self.time)
            .field("n_dof", &self.model.n_dof())
            .finish()
    }
}

impl BridgeSolver {
    /// Current time, s.
    pub fn time(&self) -> f64 {
        self.time
    }

    pub fn model(&self) -> &FeModel {
        &self.model
    }

    /// Number of retained modes (modal mode) or equations (full FE); 0 when rigid.
    pub fn size(&self) -> usize {
        match &self.structure {
            Structure::Rigid => 0,
            Structure::Full(h) => h.n(),
            Structure::Modal(m) => m.n_modes(),
        }
    }

    /// Make the accelerations consistent with loads acting at the current time (call once
    /// before the first step if the bridge starts loaded; it factorises M in full-FE mode).
    pub fn initialise(&mut self, loads: &[WheelsetLoad]) -> Result<(), BridgeError> {
        nodal_loads(&self.model, loads, &mut self.loads0);
        match &mut self.structure {
            Structure::Rigid => {}
            Structure::Full(h) => {
                self.f0.iter_mut().for_each(|x| *x = 0.0);
                self.loads0.scatter(&mut self.f0);
                h.initialise_acceleration(&self.f0)?;
            }
            Structure::Modal(m) => m.initialise_acceleration(&self.loads0),
        }
        Ok(())
    }

    /// Static equilibrium under `loads` (K u = F, at rest), for a bridge that starts loaded.
    /// Full FE factorises K once here (allocates: initialisation only).
    pub fn set_static(&mut self, loads: &[WheelsetLoad]) -> Result<(), BridgeError> {
        nodal_loads(&self.model, loads, &mut self.loads0);
        match &mut self.structure {
            Structure::Rigid => {}
            Structure::Full(h) => {
                self.f0.iter_mut().for_each(|x| *x = 0.0);
                self.loads0.scatter(&mut self.f0);
                let mut chol =
                    crate::sparse::SparseCholesky::new(&self.model.pattern, &self.model.k)
                        .map_err(HhtError::from)?;
                h.u.copy_from_slice(&self.f0);
                chol.solve_in_place(&mut h.u);
                h.v.iter_mut().for_each(|x| *x = 0.0);
                h.initialise_acceleration(&self.f0)?;
            }
            Structure::Modal(m) => m.set_static(&self.loads0),
        }
        Ok(())
    }

    /// Time and the integrator's (displacement, velocity, acceleration) vectors, borrowed:
    /// full FE per equation, modal per mode, empty when rigid.
    pub fn state_slices(&self) -> (f64, &[f64], &[f64], &[f64]) {
        match &self.structure {
            Structure::Rigid => (self.time, &[], &[], &[]),
            Structure::Full(h) => (self.time, &h.u, &h.v, &h.a),
            Structure::Modal(m) => (self.time, &m.q, &m.qd, &m.qdd),
        }
    }

    /// The integrator's (displacement, velocity, acceleration) vectors to be overwritten with a
    /// saved state in place (full FE per equation, modal per mode, empty when rigid), and its time.
    pub fn state_slices_mut(&mut self) -> (&mut f64, &mut [f64], &mut [f64], &mut [f64]) {
        match &mut self.structure {
            Structure::Rigid => (&mut self.time, &mut [], &mut [], &mut []),
            Structure::Full(h) => (&mut self.time, &mut h.u, &mut h.v, &mut h.a),
            Structure::Modal(m) => (&mut self.time, &mut m.q, &mut m.qd, &mut m.qdd),
        }
    }

    /// Advance from t to t + h with wheelset loads `start` at t and `end` at t + h (linear in
    /// between, `docs/interface.md` "Timing"). No allocation unless h differs from the previous step (full FE
    /// then refactorises K* in place).
    pub fn step(
        &mut self,
        h: f64,
        start: &[WheelsetLoad],
        end: &[WheelsetLoad],
    ) -> Result<(), BridgeError> {
        match &mut self.structure {
            Structure::Rigid => {}
            Structure::Full(hht) => {
                hht.set_step_size(h, self.time)?;
                nodal_loads(&self.model, start, &mut self.loads0);
                nodal_loads(&self.model, end, &mut self.loads1);
                self.f0.iter_mut().for_each(|x| *x = 0.0);
                self.f1.iter_mut().for_each(|x| *x = 0.0);
                self.loads0.scatter(&mut self.f0);
                self.loads1.scatter(&mut self.f1);
                hht.step(&self.f0, &self.f1);
            }
            Structure::Modal(m) => {
                if !(h.is_finite() && h > 0.0) {
                    return Err(HhtError::Step(h).into());
                }
                nodal_loads(&self.model, start, &mut self.loads0);
                nodal_loads(&self.model, end, &mut self.loads1);
                m.step(h, &self.loads0, &self.loads1);
            }
        }
        self.time += h;
        Ok(())
    }

    /// Structural track kinematics at x for a wheelset moving at `speed` (m/s).
    pub fn track(&self, x: f64, speed: f64) -> TrackKinematics {
        match &self.structure {
            Structure::Rigid => track_kinematics(&self.model, x, speed, &Zero),
            Structure::Full(h) => track_kinematics(&self.model, x, speed, &FullDofs(h)),
            Structure::Modal(m) => track_kinematics(&self.model, x, speed, m.as_ref()),
        }
    }

    /// Deck-axis displacement at x, m and rad.
    pub fn deck(&self, x: f64) -> DeckDisplacement {
        match &self.structure {
            Structure::Rigid => deck_displacement(&self.model, x, &Zero),
            Structure::Full(h) => deck_displacement(&self.model, x, &FullDofs(h)),
            Structure::Modal(m) => deck_displacement(&self.model, x, m.as_ref()),
        }
    }

    /// Names of the monitor points, in configuration order.
    pub fn monitor_names(&self) -> impl Iterator<Item = &str> {
        self.model.monitors.iter().map(|(n, _)| n.as_str())
    }

    /// Deck displacement at monitor point `i`.
    pub fn monitor(&self, i: usize) -> DeckDisplacement {
        self.deck(self.model.monitors[i].1)
    }

    /// Copy the state into `out` (reuses its buffers).
    pub fn save_state(&self, out: &mut SolverState) {
        out.time = self.time;
        out.factorised_step = self.factorised_step();
        let (u, v, a): (&[f64], &[f64], &[f64]) = match &self.structure {
            Structure::Rigid => (&[], &[], &[]),
            Structure::Full(h) => (&h.u, &h.v, &h.a),
            Structure::Modal(m) => (&m.q, &m.qd, &m.qdd),
        };
        for (dst, src) in [
            (&mut out.displacement, u),
            (&mut out.velocity, v),
            (&mut out.acceleration, a),
        ] {
            dst.clear();
            dst.extend_from_slice(src);
        }
    }

    /// The step the full FE integrator's K* is factorised for, s (0 for modal and rigid): steps
    /// within rounding of it are taken with it (`HhtIntegrator::set_step_size`), so it is part of
    /// the state.
    pub fn factorised_step(&self) -> f64 {
        match &self.structure {
            Structure::Full(h) => h.step_size(),
            _ => 0.0,
        }
    }

    /// Restore the factorised step of a saved state (no-op for modal and rigid, or for 0).
    pub fn restore_factorised_step(&mut self, h: f64) -> Result<(), BridgeError> {
        if let (Structure::Full(hht), true) = (&mut self.structure, h != 0.0) {
            hht.restore_step_size(h)?;
        }
        Ok(())
    }

    /// A fresh snapshot.
    pub fn state(&self) -> SolverState {
        let mut s = SolverState::default();
        self.save_state(&mut s);
        s
    }

    /// Restore a snapshot taken from a solver of the same kind and size.
    pub fn restore_state(&mut self, s: &SolverState) -> Result<(), BridgeError> {
        let expected = self.size();
        for got in [s.displacement.len(), s.velocity.len(), s.acceleration.len()] {
            if got != expected {
                return Err(BridgeError::State { expected, got });
            }
        }
        match &mut self.structure {
            Structure::Rigid => {}
            Structure::Full(h) => {
                h.u.copy_from_slice(&s.displacement);
                h.v.copy_from_slice(&s.velocity);
                h.a.copy_from_slice(&s.acceleration);
            }
            Structure::Modal(m) => {
                m.q.copy_from_slice(&s.displacement);
                m.qd.copy_from_slice(&s.velocity);
                m.qdd.copy_from_slice(&s.acceleration);
            }
        }
        self.restore_factorised_step(s.factorised_step)?;
        self.time = s.time;
        Ok(())
    }
}
