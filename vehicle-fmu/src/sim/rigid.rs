//! Rigid axle loads moving at constant speed: the honest placeholder train. Each wheelset carries a
//! quarter of its car's mass (carbody + 2 bogies + 4 wheelsets) as a static vertical load on the
//! track; no lateral force or moment; carbody accelerations are zero (no suspension dynamics).

use fmi2_slave::bytes::{put_f64, Reader};

use super::{SimError, TrackKinematics, VehicleMonitors, VehicleParams, VehicleSim, WheelsetLoads};
use crate::fmu::interface::Interface;
use crate::train::TrainConfig;

pub struct RigidAxleLoads {
    speed: f64,
    x0: f64,
    /// Distance of each wheelset behind the first one, m.
    offsets: Vec<f64>,
    /// Static axle load of each wheelset, N (positive).
    axle_load: Vec<f64>,
    t0: f64,
    t: f64,
}

/// Distance of each wheelset behind the train's front end, m, from the car geometry: car c's front
/// end is the sum of the preceding car lengths; its bogie pivots are `front_overhang_m` and
/// `front_overhang_m + bogie_pivot_spacing_m` behind it; wheelsets are ±wheelbase/2 about a pivot.
pub fn wheelset_distances(train: &TrainConfig) -> Vec<f64> {
    let mut out = Vec::with_capacity(train.wheelset_count());
    let mut front = 0.0;
    for car in &train.cars {
        let t = train.car_type(&car.car_type).expect("validated train");
        for pivot in [
            t.front_overhang_m,
            t.front_overhang_m + t.bogie_pivot_spacing_m,
        ] {
            out.push(front + pivot - 0.5 * t.wheelbase_m);
            out.push(front + pivot + 0.5 * t.wheelbase_m);
        }
        front += t.length_m;
    }
    out
}

/// Static load of each wheelset on the track, N: a quarter of the car's total mass times g.
pub fn static_axle_loads(train: &TrainConfig) -> Vec<f64> {
    let mut out = Vec::with_capacity(train.wheelset_count());
    for car in &train.cars {
        let t = train.car_type(&car.car_type).expect("validated train");
        let mass = t.carbody.mass_kg + 2.0 * t.bogie.mass_kg + 4.0 * t.wheelset.mass_kg;
        out.extend([0.25 * mass * train.gravity_m_per_s2; 4]);
    }
    out
}

impl RigidAxleLoads {
    pub fn new(params: &VehicleParams, iface: &Interface) -> Result<Self, SimError> {
        let train = super::load_config(params, iface)?;
        if !(params.speed.is_finite() && params.speed >= 0.0) {
            return Err(SimError::invalid(format!(
                "parameter `speed` = {} m/s: must be finite and >= 0",
                params.speed
            )));
        }
        let d = wheelset_distances(&train);
        Ok(RigidAxleLoads {
            speed: params.speed,
            x0: params.x0,
            offsets: d.iter().map(|x| x - d[0]).collect(),
            axle_load: static_axle_loads(&train),
            t0: 0.0,
            t: 0.0,
        })
    }

    fn write(&self, loads: &mut WheelsetLoads, monitors: &mut VehicleMonitors) {
        let front = self.x0 + self.speed * (self.t - self.t0);
        for k in 0..self.offsets.len() {
            loads.x[k] = front - self.offsets[k];
            loads.fy[k] = 0.0;
            loads.fz[k] = -self.axle_load[k];
            loads.mx[k] = 0.0;
            let q = 0.5 * self.axle_load[k];
            monitors.wheel[k] = [0.0, 0.0, q, q, 0.0, 0.0, 0.0, 0.0];
        }
        monitors.car.iter_mut().for_each(|c| *c = [0.0; 2]);
    }
}

impl VehicleSim for RigidAxleLoads {
    fn initialize(
        &mut self,
        t0: f64,
        _track: &TrackKinematics,
        loads: &mut WheelsetLoads,
        monitors: &mut VehicleMonitors,
    ) -> Result<(), SimError> {
        self.t0 = t0;
        self.t = t0;
        self.write(loads, monitors);
        Ok(())
    }

    fn step(
        &mut self,
        t: f64,
        h: f64,
        _track: &TrackKinematics,
        _slope: &TrackKinematics,
        loads: &mut WheelsetLoads,
        monitors: &mut VehicleMonitors,
    ) -> Result<(), SimError> {
        self.t = t + h;
        self.write(loads, monitors);
        Ok(())
    }

    fn speed(&self) -> f64 {
        self.speed
    }

    fn save_state(&self, out: &mut Vec<u8>) {
        put_f64(out, self.t0);
        put_f64(out, self.t);
    }

    fn restore_state(&mut self, bytes: &[u8]) -> Result<(), SimError> {
        let mut r = Reader::new(bytes);
        self.t0 = r.f64()?;
        self.t = r.f64()?;
        Ok(r.finish()?)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ice3_geometry_and_axle_loads() {
        let train = TrainConfig::ice3();
        let d = wheelset_distances(&train);
        assert_eq!(d.len(), 32);
        // Goicolea 2014 (`vehicle-fmu/resources/ice3.md`): nose overhang 4.76 m, wheelbase 2.5 m,
        // bogie centres 17.375 m, end car 25.835 m, middle cars 24.775 m.
        assert!((d[0] - (4.76 - 1.25)).abs() < 1e-12);
        assert!((d[1] - d[0] - 2.5).abs() < 1e-12);
        assert!((d[2] - d[0] - 17.375).abs() < 1e-12);
        // First wheelset of car 2 is one end-car length behind that of car 1, less the nose.
        assert!((d[4] - (25.835 + 3.7 - 1.25)).abs() < 1e-12);
        let q = static_axle_loads(&train);
        // Axle loads ≈ 15.5 t (cars 1–3, 6–8) and 13.85 t (cars 4–5), `vehicle-fmu/resources/ice3.md`.
        let g = train.gravity_m_per_s2;
        assert!((q[0] / g - 15_500.0).abs() < 1.0, "{}", q[0] / g);
        assert!((q[12] / g - 13_850.0).abs() < 1.0, "{}", q[12] / g);
        assert!((q[31] / g - 15_500.0).abs() < 1.0);
    }

    #[test]
    fn loads_move_at_the_speed() {
        let iface = Interface::default();
        let p = VehicleParams {
            config: "ice3.json".into(),
            speed: 80.0,
            x0: -10.0,
            ..VehicleParams::default()
        };
        let mut m = RigidAxleLoads::new(&p, &iface).unwrap();
        let mut loads = WheelsetLoads::zeros(32);
        let mut mon = VehicleMonitors {
            car: vec![[0.0; 2]; 8],
            wheel: vec![[0.0; crate::fmu::interface::WHEEL_MONITORS]; 32],
        };
        let track = TrackKinematics::zeros(32);
        m.initialize(1.0, &track, &mut loads, &mut mon).unwrap();
        assert_eq!(loads.x[0], -10.0);
        m.step(1.0, 0.5, &track, &track, &mut loads, &mut mon)
            .unwrap();
        assert!((loads.x[0] - 30.0).abs() < 1e-12);
        assert!(loads.fz.iter().all(|&f| f < 0.0));
        // Vertical equilibrium: Q_left + Q_right = −Fz.
        assert!((mon.wheel[5][2] + mon.wheel[5][3] + loads.fz[5]).abs() < 1e-9);
    }
}
