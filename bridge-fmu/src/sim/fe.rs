//! The bridge behind the FMU: the structure ([`BridgeSolver`]: rigid, full FE or modal) plus the
//! track irregularities ([`TrackIrregularity`]), over the plain data of [`super`].
//!
//! Track outputs at wheelset k (`docs/interface.md`) = structural kinematics of the track centreline at
//! x_k (rails rigidly attached to the deck, paper A7–A8) + irregularity at x_k. The rates follow
//! the point: ẏ = ∂y/∂t + v ∂y/∂x. The speed v of each wheelset is the slope of its position
//! input when the importer gives input derivatives, otherwise the difference of its last two
//! position inputs over the last step (exact at constant speed), and 0 before any step.

use std::path::Path;

use fmi2_slave::bytes::{put_f64, put_f64s, put_u32, Reader};
use track_interface::WheelsetLoad;

use super::{BridgeParams, BridgeSim, SimError, StructureChoice, TrackKinematics, WheelsetLoads};
use crate::bridge::{Bridge, BridgeSolver, ModalSelection, SolverSettings, StructureMode};
use crate::config::BridgeConfig;
use crate::fmu::interface::Interface;
use crate::irregularity::{IrregularitySettings, TrackIrregularity};

/// Tag at the start of a serialised state (guards against foreign bytes).
const STATE_MAGIC: u32 = 0x4252_4648; // "BRFH"

/// Bridge structure + irregularities, stepping with the FMU's communication step.
pub struct FeBridge {
    solver: BridgeSolver,
    irregularity: TrackIrregularity,
    /// For each monitor of the packed interface, its index in the bridge description.
    monitor_index: Vec<usize>,
    /// Loads at the start and end of the current step (reused buffers).
    start: Vec<WheelsetLoad>,
    end: Vec<WheelsetLoad>,
    /// Position inputs of the previous step, m, and that step's length, s (0: none yet).
    x_prev: Vec<f64>,
    h_prev: f64,
    /// Speeds used for the current outputs, m/s.
    speed: Vec<f64>,
}

fn err(context: &str, e: impl std::fmt::Display) -> SimError {
    SimError::Invalid(format!("{context}: {e}"))
}

const IRREGULARITY: &str = "parameter `irregularity`";

/// Read and check an irregularity settings file; an invalid field is reported with the file.
fn read_irregularity_settings(path: &Path) -> Result<IrregularitySettings, SimError> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| err(IRREGULARITY, format!("cannot read {}: {e}", path.display())))?;
    let settings =
        IrregularitySettings::from_json_str(path, &text).map_err(|e| err(IRREGULARITY, e))?;
    settings
        .validate()
        .map_err(|e| err(IRREGULARITY, format!("{}: {e}", path.display())))?;
    Ok(settings)
}

/// Read an irregularity settings file; a relative `file` inside it is taken from its directory.
fn load_irregularity(path: &Path) -> Result<TrackIrregularity, SimError> {
    let settings = read_irregularity_settings(path)?;
    TrackIrregularity::from_settings(&settings, path.parent()).map_err(|e| err(IRREGULARITY, e))
}

fn missing_config(params: &BridgeParams) -> SimError {
    err(
        "parameter `config`",
        format!(
            "bridge description {} does not exist",
            params.config.display()
        ),
    )
}

fn check_alpha(alpha: f64) -> Result<(), SimError> {
    if (0.0..=1.0 / 3.0).contains(&alpha) {
        Ok(())
    } else {
        Err(SimError::invalid(format!(
            "parameter `alpha` = {alpha}: HHT alpha must lie in [0, 1/3]"
        )))
    }
}

/// The cheap part of [`FeBridge::new`]: parse and validate the bridge description and the
/// irregularity settings and check `alpha`, without assembling, solving or sampling anything.
pub fn check_inputs(params: &BridgeParams) -> Result<(), SimError> {
    if params.config.exists() {
        BridgeConfig::from_file(&params.config).map_err(|e| err("parameter `config`", e))?;
    } else if !params.config_is_default {
        return Err(missing_config(params));
    }
    check_alpha(params.alpha)?;
    if let Some(p) = &params.irregularity {
        read_irregularity_settings(p)?;
    }
    Ok(())
}

impl FeBridge {
    pub fn new(params: &BridgeParams, iface: &Interface) -> Result<Self, SimError> {
        let ctx = "parameter `config`";
        let bridge = if params.config.exists() {
            Bridge::from_file(&params.config).map_err(|e| err(ctx, e))?
        } else if params.config_is_default {
            // The FMU's resources were not given (some importers): the compiled-in default.
            Bridge::las_piedras().map_err(|e| err(ctx, e))?
        } else {
            return Err(missing_config(params));
        };
        let mode = match params.structure {
            StructureChoice::Rigid => StructureMode::Rigid,
            StructureChoice::FullFe => StructureMode::FullFe,
            StructureChoice::Modal if params.cutoff_hz > 0.0 => {
                StructureMode::Modal(ModalSelection::CutoffHz(params.cutoff_hz))
            }
            StructureChoice::Modal => {
                if params.modes == 0 {
                    return Err(SimError::invalid(
                        "parameter `modes` = 0: modal superposition needs at least one mode \
                         (or set `cutoff_frequency` > 0)",
                    ));
                }
                StructureMode::Modal(ModalSelection::Count(params.modes))
            }
        };
        check_alpha(params.alpha)?;
        let k = iface.wheelsets;
        let solver = bridge
            .solver(SolverSettings {
                mode,
                alpha: params.alpha,
                step: 1e-3,
                wheelsets: k,
            })
            .map_err(|e| err("bridge solver", e))?;
        let names: Vec<&str> = solver.monitor_names().collect();
        let monitor_index = iface
            .monitors
            .iter()
            .map(|m| {
                names.iter().position(|n| n == m).ok_or_else(|| {
                    SimError::invalid(format!(
                        "parameter `config`: {} has no monitor point {m:?}, which this FMU's \
                         interface declares (its monitors: {names:?}); pack an FMU for this \
                         bridge with `viaduct pack --bridge {}`",
                        params.config.display(),
                        params.config.display()
                    ))
                })
            })
            .collect::<Result<Vec<_>, _>>()?;
        let irregularity = match &params.irregularity {
            None => TrackIrregularity::none(),
            Some(p) => load_irregularity(p)?,
        };
        Ok(FeBridge {
            solver,
            irregularity,
            monitor_index,
            start: vec![WheelsetLoad::default(); k],
            end: vec![WheelsetLoad::default(); k],
            x_prev: vec![0.0; k],
            h_prev: 0.0,
            speed: vec![0.0; k],
        })
    }

    /// Number of structural unknowns (equations or modes).
    pub fn size(&self) -> usize {
        self.solver.size()
    }

    fn write(&self, track: &mut TrackKinematics, monitors: &mut [[f64; 3]]) {
        for (k, p) in self.end.iter().enumerate() {
            let v = self.speed[k];
            let structure = self.solver.track(p.x, v);
            track.set(k, &self.irregularity.sample(p.x).added_to(&structure, v));
        }
        for (out, &i) in monitors.iter_mut().zip(&self.monitor_index) {
            let d = self.solver.monitor(i);
            *out = [d.uy, d.uz, d.rx];
        }
    }
}

fn fill(dst: &mut [WheelsetLoad], l: &WheelsetLoads, slope: Option<(&WheelsetLoads, f64)>) {
    for (k, w) in dst.iter_mut().enumerate() {
        *w = match slope {
            Some((s, h)) => l.get(k).advanced(&s.get(k), h),
            None => l.get(k),
        };
    }
}

impl BridgeSim for FeBridge {
    fn initialize(
        &mut self,
        _t0: f64,
        loads: &WheelsetLoads,
        track: &mut TrackKinematics,
        monitors: &mut [[f64; 3]],
    ) -> Result<(), SimError> {
        fill(&mut self.end, loads, None);
        // Wheelsets already on the deck at t0: start from the static deflection under them.
        let on_deck = self.end.iter().any(|w| {
            w.x >= 0.0
                && w.x <= self.solver.model().length
                && (w.fy != 0.0 || w.fz != 0.0 || w.mx != 0.0)
        });
        if on_deck {
            self.solver
                .set_static(&self.end)
                .map_err(|e| err("static state at t0", e))?;
        }
        self.speed.iter_mut().for_each(|v| *v = 0.0);
        self.h_prev = 0.0;
        self.write(track, monitors);
        Ok(())
    }

    fn step(
        &mut self,
        t: f64,
        h: f64,
        loads: &WheelsetLoads,
        slope: &WheelsetLoads,
        track: &mut TrackKinematics,
        monitors: &mut [[f64; 3]],
    ) -> Result<(), SimError> {
        let _ = t;
        fill(&mut self.start, loads, None);
        fill(&mut self.end, loads, Some((slope, h)));
        for k in 0..self.end.len() {
            self.speed[k] = if slope.x[k] != 0.0 {
                slope.x[k]
            } else if self.h_prev > 0.0 {
                (loads.x[k] - self.x_prev[k]) / self.h_prev
            } else {
                0.0
            };
        }
        self.solver
            .step(h, &self.start, &self.end)
            .map_err(|source| SimError::Step { t, h, source })?;
        self.x_prev.copy_from_slice(&loads.x);
        self.h_prev = h;
        self.write(track, monitors);
        Ok(())
    }

    fn save_state(&self, out: &mut Vec<u8>) {
        let (time, u, v, a) = self.solver.state_slices();
        put_u32(out, STATE_MAGIC);
        put_f64(out, time);
        put_f64(out, self.h_prev);
        put_f64(out, self.solver.factorised_step());
        put_f64s(out, &self.x_prev);
        put_f64s(out, &self.speed);
        for w in &self.end {
            for x in w.to_array() {
                put_f64(out, x);
            }
        }
        put_f64s(out, u);
        put_f64s(out, v);
        put_f64s(out, a);
    }

    fn restore_state(&mut self, bytes: &[u8]) -> Result<(), SimError> {
        let bad = |what: &str| SimError::State(format!("bridge FMU state: {what}"));
        let mut r = Reader::new(bytes);
        if r.u32()? != STATE_MAGIC {
            return Err(bad("not a state of this bridge model"));
        }
        let k = self.end.len();
        let n = self.solver.size();
        let time = r.f64()?;
        let h_prev = r.f64()?;
        let factorised_step = r.f64()?;
        if !(factorised_step.is_finite() && factorised_step >= 0.0) {
            return Err(bad(&format!("factorised step {factorised_step} s")));
        }
        read_into(&mut r, &mut self.x_prev, "previous positions")?;
        read_into(&mut r, &mut self.speed, "speeds")?;
        for w in self.end.iter_mut() {
            *w = WheelsetLoad {
                x: r.f64()?,
                fy: r.f64()?,
                fz: r.f64()?,
                mx: r.f64()?,
            };
        }
        // The integrator's vectors are read in place (≈ 3 × 8 bytes per equation at every
        // rollback): their lengths and the end of the state are checked first, so a bad state
        // changes nothing.
        let mut check = r.clone();
        for what in ["displacements", "velocities", "accelerations"] {
            let got = check.u64()? as usize;
            if got != n {
                return Err(bad(&format!(
                    "{what}: {got} values where this model has {n}"
                )));
            }
            check.take(8 * n)?;
        }
        check.finish()?;
        let (t, u, v, a) = self.solver.state_slices_mut();
        read_into(&mut r, u, "displacements")?;
        read_into(&mut r, v, "velocities")?;
        read_into(&mut r, a, "accelerations")?;
        *t = time;
        debug_assert_eq!(self.x_prev.len(), k);
        self.h_prev = h_prev;
        self.solver
            .restore_factorised_step(factorised_step)
            .map_err(|e| SimError::State(format!("bridge FMU state: {e}")))
    }
}

/// Read a length-prefixed f64 array into `dst` without allocating; its length must match.
fn read_into(r: &mut Reader<'_>, dst: &mut [f64], what: &str) -> Result<(), SimError> {
    let n = r.u64()? as usize;
    if n != dst.len() {
        return Err(SimError::State(format!(
            "bridge FMU state: {what}: {n} values where this model has {}",
            dst.len()
        )));
    }
    Ok(r.f64_into(dst)?)
}
