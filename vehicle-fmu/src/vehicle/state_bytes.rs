//! FMU state serialisation (fmi2SerializeFMUstate): the train state as little-endian bytes.
//!
//! Only plain numbers are written; the per-wheelset contact results are recomputed on reading
//! from the stored relative states and lagged normal forces, which reproduces them bit for bit
//! (the contact evaluation is a deterministic function of those inputs).

use super::car::{CarState, ContactJacobian};
use super::track::{TrackInput, TrackKinematics};
use super::{Train, TrainState, VehicleError};
use crate::contact::{WheelsetForces, WheelsetRelativeState};
use crate::multibody::layout::WHEELSETS;
use nalgebra::SMatrix;

/// "VIADVTS3": identifies the format (and its version).
const MAGIC: u64 = 0x5649_4144_5654_5333;

use fmi2_slave::bytes::{put_f64 as put, put_f64_slice as put_all, put_u64};

fn relative_array(s: &WheelsetRelativeState) -> [f64; 8] {
    [
        s.dy, s.dz, s.drx, s.drz, s.dy_dot, s.dz_dot, s.drx_dot, s.drz_dot,
    ]
}

fn bits(s: &WheelsetRelativeState) -> [u64; 8] {
    relative_array(s).map(f64::to_bits)
}

/// The project's state reader (`fmi2_slave::bytes`), its errors as the train's.
struct Reader<'a>(fmi2_slave::bytes::Reader<'a>);

fn state_error(e: fmi2_slave::ModelError) -> VehicleError {
    VehicleError::State { reason: e.message }
}

impl Reader<'_> {
    fn u64(&mut self) -> Result<u64, VehicleError> {
        self.0.u64().map_err(state_error)
    }
    fn f64(&mut self) -> Result<f64, VehicleError> {
        self.0.f64().map_err(state_error)
    }
    fn fill(&mut self, out: &mut [f64]) -> Result<(), VehicleError> {
        self.0.f64_into(out).map_err(state_error)
    }
    fn array<const N: usize>(&mut self) -> Result<[f64; N], VehicleError> {
        let mut a = [0.0; N];
        self.fill(&mut a)?;
        Ok(a)
    }
}

/// Append the state of a train at `time` with these cars and track inputs to `out` as bytes.
fn write_state<'a>(
    out: &mut Vec<u8>,
    time: f64,
    cars: impl ExactSizeIterator<Item = &'a CarState>,
    inputs: &[TrackInput],
) {
    put_u64(out, MAGIC);
    put_u64(out, cars.len() as u64);
    put_u64(out, inputs.len() as u64);
    put(out, time);
    for c in cars {
        put_all(out, c.q.as_slice());
        put_all(out, c.v.as_slice());
        put_all(out, c.a.as_slice());
        put_all(out, &c.dashpot);
        put_all(out, c.contact_force.as_slice());
        for s in &c.contact_input {
            put_all(out, &relative_array(s));
        }
        put_all(out, c.contact_lag.as_flattened());
        for l in &c.layer {
            put_all(out, l.u.as_slice());
            put_all(out, l.v.as_slice());
            put_all(out, l.a.as_slice());
        }
        match &c.jacobian {
            None => put_u64(out, 0),
            Some(blocks) => {
                put_u64(out, 1);
                for b in blocks {
                    put_all(out, b.forces.as_slice());
                    put_all(out, b.on_track.as_slice());
                }
            }
        }
    }
    for i in inputs {
        put_all(out, &i.value.to_array());
        put_all(out, &i.slope.to_array());
        put(out, i.t_ref);
    }
}

impl TrainState {
    /// Append the state to `out` as bytes.
    pub fn write_bytes(&self, out: &mut Vec<u8>) {
        write_state(out, self.time, self.cars.iter(), &self.inputs);
    }
}

impl Train {
    /// Append the train's state to `out` as [`TrainState::write_bytes`] does, without copying it
    /// into a [`TrainState`] first.
    pub fn write_state_bytes(&self, out: &mut Vec<u8>) {
        write_state(
            out,
            self.time,
            self.cars.iter().map(|c| &c.state),
            &self.inputs,
        );
    }
}

impl Train {
    /// The contact results of wheelset `w` of car `c` for the relative state and lagged normal
    /// forces of `st`, if the state at the start of the last step had exactly these (bit for bit):
    /// the contact evaluation is a deterministic function of them, so its stored result is the
    /// one a new evaluation would give. An implicit co-simulation restores that state at every
    /// iteration, which then costs no contact evaluation.
    fn known_contact(&self, c: usize, w: usize, st: &CarState) -> Option<WheelsetForces> {
        let start = self.backup.get(c).filter(|_| self.backup_valid)?;
        let same_input = bits(&start.contact_input[w]) == bits(&st.contact_input[w]);
        let same_lag =
            start.contact_lag[w].map(f64::to_bits) == st.contact_lag[w].map(f64::to_bits);
        let f = start.contact[w];
        // A lifted wheel is an error of `forces`, not a result: evaluate it again.
        let in_contact = f.normal.iter().all(|&n| n > 0.0);
        (same_input && same_lag && in_contact).then_some(f)
    }

    /// Restore a state written by [`TrainState::write_bytes`] for a train of the same layout.
    pub fn restore_bytes(&mut self, bytes: &[u8]) -> Result<(), VehicleError> {
        let mut r = Reader(fmi2_slave::bytes::Reader::new(bytes));
        if r.u64()? != MAGIC {
            return Err(VehicleError::State {
                reason: "not a vehicle state (bad magic number)".into(),
            });
        }
        let (n_cars, n_inputs) = (r.u64()? as usize, r.u64()? as usize);
        if n_cars != self.cars().len() || n_inputs != self.wheelset_count() {
            return Err(VehicleError::State {
                reason: format!(
                    "state of a train with {n_cars} cars / {n_inputs} wheelsets, this one has {} / {}",
                    self.cars().len(),
                    self.wheelset_count()
                ),
            });
        }
        let time = r.f64()?;
        let mut cars = Vec::with_capacity(n_cars);
        for c in 0..n_cars {
            let mut st = CarState::zero();
            r.fill(st.q.as_mut_slice())?;
            r.fill(st.v.as_mut_slice())?;
            r.fill(st.a.as_mut_slice())?;
            r.fill(&mut st.dashpot)?;
            r.fill(st.contact_force.as_mut_slice())?;
            for w in 0..WHEELSETS {
                let [dy, dz, drx, drz, dy_dot, dz_dot, drx_dot, drz_dot] = r.array()?;
                st.contact_input[w] = WheelsetRelativeState {
                    dy,
                    dz,
                    drx,
                    drz,
                    dy_dot,
                    dz_dot,
                    drx_dot,
                    drz_dot,
                };
            }
            r.fill(st.contact_lag.as_flattened_mut())?;
            for l in st.layer.iter_mut() {
                r.fill(l.u.as_mut_slice())?;
                r.fill(l.v.as_mut_slice())?;
                r.fill(l.a.as_mut_slice())?;
            }
            st.jacobian = match r.u64()? {
                0 => None,
                1 => {
                    let mut blocks = [ContactJacobian {
                        forces: SMatrix::zeros(),
                        on_track: SMatrix::zeros(),
                    }; WHEELSETS];
                    for b in blocks.iter_mut() {
                        r.fill(b.forces.as_mut_slice())?;
                        r.fill(b.on_track.as_mut_slice())?;
                    }
                    Some(blocks)
                }
                flag => {
                    return Err(VehicleError::State {
                        reason: format!("car {}: contact Jacobian flag {flag}, not 0 or 1", c + 1),
                    })
                }
            };
            let contact = self.contact_model(c);
            for w in 0..WHEELSETS {
                if let Some(f) = self.known_contact(c, w, &st) {
                    st.contact[w] = f;
                    continue;
                }
                let f: WheelsetForces = contact
                    .forces(&st.contact_input[w], st.contact_lag[w])
                    .map_err(|source| VehicleError::Contact {
                        car: self.cars()[c].name.clone(),
                        wheelset: w + 1,
                        train_wheelset: 4 * c + w + 1,
                        time,
                        source,
                    })?;
                st.contact[w] = f;
            }
            cars.push(st);
        }
        let mut inputs = Vec::with_capacity(n_inputs);
        for _ in 0..n_inputs {
            inputs.push(TrackInput {
                value: TrackKinematics::from_array(r.array()?),
                slope: TrackKinematics::from_array(r.array()?),
                t_ref: r.f64()?,
            });
        }
        r.0.finish().map_err(state_error)?;
        self.restore_state(&TrainState { time, cars, inputs })
    }
}
