//! What the bridge FMU drives: a [`BridgeSim`] over plain per-wheelset data (DESIGN §3).

use std::path::PathBuf;

use fmi2_slave::ModelError;

use super::interface::Interface;

/// Vehicle → bridge, per wheelset k (index k − 1): position and loads on the track.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct WheelsetLoads {
    /// Position along the track, m.
    pub x: Vec<f64>,
    /// Lateral force on the track, N.
    pub fy: Vec<f64>,
    /// Vertical force on the track, N (weight gives Fz < 0).
    pub fz: Vec<f64>,
    /// Moment about +x on the track, N·m.
    pub mx: Vec<f64>,
}

impl WheelsetLoads {
    pub fn zeros(k: usize) -> Self {
        WheelsetLoads {
            x: vec![0.0; k],
            fy: vec![0.0; k],
            fz: vec![0.0; k],
            mx: vec![0.0; k],
        }
    }
}

/// Bridge → vehicle, per wheelset: track kinematics at x = wheelset[k].x.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct TrackKinematics {
    /// Lateral displacement, m.
    pub y: Vec<f64>,
    /// Vertical displacement, m.
    pub z: Vec<f64>,
    /// Roll, rad.
    pub rx: Vec<f64>,
    /// Yaw ∂y/∂x, rad.
    pub rz: Vec<f64>,
    /// Lateral rate following the point, m/s.
    pub vy: Vec<f64>,
    /// Vertical rate following the point, m/s.
    pub vz: Vec<f64>,
    /// Roll rate following the point, rad/s.
    pub wx: Vec<f64>,
}

impl TrackKinematics {
    pub fn zeros(k: usize) -> Self {
        TrackKinematics {
            y: vec![0.0; k],
            z: vec![0.0; k],
            rx: vec![0.0; k],
            rz: vec![0.0; k],
            vy: vec![0.0; k],
            vz: vec![0.0; k],
            wx: vec![0.0; k],
        }
    }
}

/// How the structure responds (FMU parameter `structure`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum StructureChoice {
    /// `"rigid"`: track on rigid ground everywhere (irregularities only).
    Rigid,
    /// `"fe"`: the full finite-element model, HHT-α (default).
    FullFe,
    /// `"modal"`: modal superposition over the lowest `modes` modes, or over all modes up to
    /// `cutoff_frequency` when that is > 0.
    Modal,
}

impl StructureChoice {
    /// Parse the parameter value; the error names the parameter and the value.
    pub fn parse(value: &str) -> Result<Self, ModelError> {
        match value {
            "rigid" => Ok(StructureChoice::Rigid),
            "fe" => Ok(StructureChoice::FullFe),
            "modal" => Ok(StructureChoice::Modal),
            other => Err(ModelError::error(format!(
                "parameter `structure` = {other:?}: expected \"fe\", \"modal\" or \"rigid\""
            ))),
        }
    }
}

/// Parameters of the bridge FMU as set by the importer.
#[derive(Clone, Debug, PartialEq)]
pub struct BridgeParams {
    /// The bridge description (JSON), already resolved against the resources directory.
    pub config: PathBuf,
    /// True when `config` is the parameter's start value (the shipped default).
    pub config_is_default: bool,
    /// Structure model (parameter `structure`).
    pub structure: StructureChoice,
    /// Number of modes kept by modal superposition (parameter `modes`, ≥ 1).
    pub modes: usize,
    /// Modal cut-off frequency, Hz (parameter `cutoff_frequency`; 0 = use `modes`).
    pub cutoff_hz: f64,
    /// HHT α of the structure's integrator, dimensionless, in [0, 1/3] (parameter `alpha`).
    pub alpha: f64,
    /// Irregularity settings JSON (parameter `irregularity`, resolved like `config`);
    /// `None` = perfect track (parameter value `"none"`).
    pub irregularity: Option<PathBuf>,
}

impl BridgeParams {
    /// The FMU's defaults for a given bridge description (used by the monolithic solver and
    /// tests that drive a [`BridgeSim`] without FMI).
    pub fn with_config(config: PathBuf) -> Self {
        BridgeParams {
            config,
            config_is_default: false,
            structure: StructureChoice::FullFe,
            modes: 30,
            cutoff_hz: 0.0,
            alpha: 0.05,
            irregularity: None,
        }
    }
}

/// A bridge model as the FMU sees it. Loads over a step are linear: `loads + slope · (τ − t)`
/// (slope zero when the importer gave no input derivatives). `monitors[i]` = [uy, uz, rx] of
/// monitor point i of the [`Interface`].
pub trait BridgeSim {
    /// Static state under `loads` at `t0`; write the outputs.
    fn initialize(
        &mut self,
        t0: f64,
        loads: &WheelsetLoads,
        track: &mut TrackKinematics,
        monitors: &mut [[f64; 3]],
    ) -> Result<(), ModelError>;

    /// Advance from t to t + h; write the outputs at t + h.
    #[allow(clippy::too_many_arguments)]
    fn step(
        &mut self,
        t: f64,
        h: f64,
        loads: &WheelsetLoads,
        slope: &WheelsetLoads,
        track: &mut TrackKinematics,
        monitors: &mut [[f64; 3]],
    ) -> Result<(), ModelError>;

    /// Internal state as bytes (bit-exact).
    fn save_state(&self, out: &mut Vec<u8>);

    fn restore_state(&mut self, bytes: &[u8]) -> Result<(), ModelError>;
}

/// The bridge model behind the FMU: structure (rigid, full FE or modal, by `params.structure`)
/// plus track irregularities ([`super::fe::FeBridge`]).
pub fn build(params: &BridgeParams, iface: &Interface) -> Result<Box<dyn BridgeSim>, ModelError> {
    Ok(Box::new(super::fe::FeBridge::new(params, iface)?))
}
