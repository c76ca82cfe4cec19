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
use crate::multibody::{CarVector, ANTI_YAW_PER_CAR, CAR_DOFS};
use nalgebra::SMatrix;

/// "VIADVTS3": identifies the format (and its version).
const MAGIC: u64 = 0x5649_4144_5654_5333;

use fmi2_slave::bytes::{put_f64 as put, put_u64};

fn put_vec(out: &mut Vec<u8>, v: &CarVector) {
    for x in v.iter() {
        put(out, *x);
    }
}

fn put_kin(out: &mut Vec<u8>, k: &TrackKinematics) {
    for x in k.to_array() {
        put(out, x);
    }
}

fn bits(s: &WheelsetRelativeState) -> [u64; 8] {
    [
        s.dy, s.dz, s.drx, s.drz, s.dy_dot, s.dz_dot, s.drx_dot, s.drz_dot,
    ]
    .map(f64::to_bits)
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
    fn vec(&mut self) -> Result<CarVector, VehicleError> {
        let mut v = CarVector::zeros();
        for i in 0..CAR_DOFS {
            v[i] = self.f64()?;
        }
        Ok(v)
    }
    fn kin(&mut self) -> Result<TrackKinematics, VehicleError> {
        let mut k = [0.0; 7];
        for x in k.iter_mut() {
            *x = self.f64()?;
        }
        Ok(TrackKinematics::from_array(k))
    }
}

impl TrainState {
    /// Append the state to `out` as bytes.
    pub fn write_bytes(&self, out: &mut Vec<u8>) {
        put_u64(out, MAGIC);
        put_u64(out, self.cars.len() as u64);
        put_u64(out, self.inputs.len() as u64);
        put(out, self.time);
        for c in &self.cars {
            put_vec(out, &c.q);
            put_vec(out, &c.v);
            put_vec(out, &c.a);
            for d in c.dashpot {
                put(out, d);
            }
            put_vec(out, &c.contact_force);
            for s in &c.contact_input {
                for x in [
                    s.dy, s.dz, s.drx, s.drz, s.dy_dot, s.dz_dot, s.drx_dot, s.drz_dot,
                ] {
                    put(out, x);
                }
            }
            for n in &c.contact_lag {
                put(out, n[0]);
                put(out, n[1]);
            }
            for l in &c.layer {
                for x in l.u.iter().chain(l.v.iter()).chain(l.a.iter()) {
                    put(out, *x);
                }
            }
            match &c.jacobian {
                None => put_u64(out, 0),
                Some(blocks) => {
                    put_u64(out, 1);
                    for b in blocks {
                        for x in b.forces.iter().chain(b.on_track.iter()) {
                            put(out, *x);
                        }
                    }
                }
            }
        }
        for i in &self.inputs {
            put_kin(out, &i.value);
            put_kin(out, &i.slope);
            put(out, i.t_ref);
        }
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
            st.q = r.vec()?;
            st.v = r.vec()?;
            st.a = r.vec()?;
            for d in 0..ANTI_YAW_PER_CAR {
                st.dashpot[d] = r.f64()?;
            }
            st.contact_force = r.vec()?;
            for w in 0..WHEELSETS {
                st.contact_input[w] = WheelsetRelativeState {
                    dy: r.f64()?,
                    dz: r.f64()?,
                    drx: r.f64()?,
                    drz: r.f64()?,
                    dy_dot: r.f64()?,
                    dz_dot: r.f64()?,
                    drx_dot: r.f64()?,
                    drz_dot: r.f64()?,
                };
            }
            for w in 0..WHEELSETS {
                st.contact_lag[w] = [r.f64()?, r.f64()?];
            }
            for l in st.layer.iter_mut() {
                for x in l.u.iter_mut().chain(l.v.iter_mut()).chain(l.a.iter_mut()) {
                    *x = r.f64()?;
                }
            }
            st.jacobian = match r.u64()? {
                0 => None,
                1 => {
                    let mut blocks = [ContactJacobian {
                        forces: SMatrix::zeros(),
                        on_track: SMatrix::zeros(),
                    }; WHEELSETS];
                    for b in blocks.iter_mut() {
                        for x in b.forces.iter_mut().chain(b.on_track.iter_mut()) {
                            *x = r.f64()?;
                        }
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
                value: r.kin()?,
                slope: r.kin()?,
                t_ref: r.f64()?,
            });
        }
        r.0.finish().map_err(state_error)?;
        self.restore_state(&TrainState { time, cars, inputs })
    }
}
