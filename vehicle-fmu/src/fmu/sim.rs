//! What the vehicle FMU drives: a [`VehicleSim`] over plain per-wheelset data (DESIGN §3).

use std::path::PathBuf;

use fmi2_slave::ModelError;

use super::interface::Interface;
use crate::contact::TangentialMethod;
use crate::train::TrainConfig;

/// Bridge → vehicle, per wheelset k (index k − 1): track kinematics at the wheelset.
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

/// Vehicle → bridge, per wheelset: position and the loads on the track.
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

/// Monitor outputs: per car [ay, az]; per wheelset the `WHEEL_QUANTITIES` in order.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct VehicleMonitors {
    pub car: Vec<[f64; 2]>,
    pub wheel: Vec<[f64; 7]>,
}

/// Parameters of the vehicle FMU as set by the importer.
#[derive(Clone, Debug, PartialEq)]
pub struct VehicleParams {
    /// The train description (JSON), resolved against the resources directory.
    pub config: PathBuf,
    /// Constant running speed, m/s.
    pub speed: f64,
    /// Position of the first wheelset at the start time, m.
    pub x0: f64,
    /// Which physics runs behind the FMU (parameter `model`).
    pub model: ModelKind,
    /// Tangential contact method (parameter `contact_method`), multibody only.
    pub contact_method: TangentialMethod,
    /// Friction coefficient, 1; `None` = the train file's value (parameter `friction` <= 0).
    pub friction: Option<f64>,
    /// Largest internal step of the multibody integrator, s (parameter `internal_step`).
    pub internal_step: f64,
    /// Add the yaw-angle term −Δθz to the lateral creepage (parameter `yaw_angle_creepage`;
    /// the printed paper eq. 5b omits it; see docs/contact.md "Defaults of the vehicle").
    pub yaw_angle_creepage: bool,
}

impl Default for VehicleParams {
    /// The FMU's start values (interface.rs).
    fn default() -> Self {
        VehicleParams {
            config: super::interface::DEFAULT_CONFIG.into(),
            speed: super::interface::DEFAULT_SPEED,
            x0: 0.0,
            model: ModelKind::Multibody,
            contact_method: TangentialMethod::Table,
            friction: None,
            internal_step: super::interface::DEFAULT_INTERNAL_STEP,
            yaw_angle_creepage: true,
        }
    }
}

/// The physics behind the vehicle FMU (string parameter `model`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ModelKind {
    /// `"multibody"` (default): the ICE 3 multibody with wheel–rail contact ([`super::multibody`]).
    Multibody,
    /// `"rigid"`: static axle loads moving at constant speed ([`super::rigid`]), for tests of the
    /// coupling and the FMI layer that want closed-form outputs.
    Rigid,
}

impl ModelKind {
    pub fn parse(value: &str) -> Result<Self, ModelError> {
        match value {
            "multibody" => Ok(ModelKind::Multibody),
            "rigid" => Ok(ModelKind::Rigid),
            v => Err(ModelError::error(format!(
                "parameter `model` = \"{v}\": must be \"multibody\" or \"rigid\""
            ))),
        }
    }
}

/// Parse the `contact_method` parameter; FASTSIM runs with a 10 × 10 grid (as the vehicle benchmark).
pub fn parse_contact_method(value: &str) -> Result<TangentialMethod, ModelError> {
    match value {
        "table" => Ok(TangentialMethod::Table),
        "fastsim" => Ok(TangentialMethod::Fastsim { grid: 10 }),
        "linear" => Ok(TangentialMethod::Linear),
        v => Err(ModelError::error(format!(
            "parameter `contact_method` = \"{v}\": must be \"table\", \"fastsim\" or \"linear\""
        ))),
    }
}

/// The train description named by `config` (the shipped default is compiled in, so it also works
/// without a resources directory), checked against the K the FMU was packed for.
pub fn load_config(params: &VehicleParams, iface: &Interface) -> Result<TrainConfig, ModelError> {
    let train = if !params.config.exists()
        && params.config.file_name() == Some(super::interface::DEFAULT_CONFIG.as_ref())
    {
        TrainConfig::ice3()
    } else {
        TrainConfig::from_file(&params.config)
            .map_err(|e| ModelError::error(format!("parameter `config`: {e}")))?
    };
    if train.wheelset_count() != iface.wheelsets {
        return Err(ModelError::error(format!(
            "parameter `config`: the train in {} has {} wheelsets but this FMU was packed for \
             K = {} (repack with `viaduct pack --wheelsets {}`)",
            params.config.display(),
            train.wheelset_count(),
            iface.wheelsets,
            train.wheelset_count()
        )));
    }
    Ok(train)
}

/// A vehicle model as the FMU sees it. Track inputs over a step are `track + slope · (τ − t)`.
pub trait VehicleSim {
    /// Static equilibrium at `t0`; write the outputs (positions and static loads valid at t0).
    fn initialize(
        &mut self,
        t0: f64,
        track: &TrackKinematics,
        loads: &mut WheelsetLoads,
        monitors: &mut VehicleMonitors,
    ) -> Result<(), ModelError>;

    /// Advance from t to t + h; write the outputs at t + h.
    #[allow(clippy::too_many_arguments)]
    fn step(
        &mut self,
        t: f64,
        h: f64,
        track: &TrackKinematics,
        slope: &TrackKinematics,
        loads: &mut WheelsetLoads,
        monitors: &mut VehicleMonitors,
    ) -> Result<(), ModelError>;

    /// Running speed, m/s: the time derivative of every `wheelset[k].x`.
    fn speed(&self) -> f64;

    /// Internal state as bytes (bit-exact).
    fn save_state(&self, out: &mut Vec<u8>);

    fn restore_state(&mut self, bytes: &[u8]) -> Result<(), ModelError>;
}

/// The vehicle model behind the FMU, chosen by the parameter `model`: the multibody train
/// ([`super::multibody::MultibodySim`], default) or rigid moving axle loads
/// ([`super::rigid::RigidAxleLoads`]).
pub fn build(params: &VehicleParams, iface: &Interface) -> Result<Box<dyn VehicleSim>, ModelError> {
    Ok(match params.model {
        ModelKind::Multibody => Box::new(super::multibody::MultibodySim::new(params, iface)?),
        ModelKind::Rigid => Box::new(super::rigid::RigidAxleLoads::new(params, iface)?),
    })
}
