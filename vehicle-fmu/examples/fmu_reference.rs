//! Reference run of the multibody train called directly (not through the FMU), for the fmpy test
//! of the packed vehicle FMU (tests/test_vehicle_multibody.py): the inputs it feeds and every
//! output the FMU has, after initialisation and after each communication step, as a CSV of
//! f64 bit patterns (hex) so that the comparison can be exact.
//!
//! The track: rigid, lowered by 1 mm everywhere, with a lateral alignment sinusoid
//! y = a sin(2π x / λ) from x = 0 on (the train starts on the straight part: its static
//! equilibrium is solved against the inputs at t0).
//!
//! Run: `cargo run --release -p vehicle-fmu --example fmu_reference -- OUT.csv [key=value ...]`
//! keys: config (train JSON; default the shipped ICE 3), method (table|fastsim|linear),
//! speed (m/s), x0 (m), t0 (s), h (s), steps, amplitude (m), wavelength (m), internal_step (s).

use std::fmt::Write as _;
use std::path::PathBuf;

use track_interface::{variable_name, TRACK, TRACK_QUANTITIES};
use vehicle_fmu::fmu::interface::{self, Interface};
use vehicle_fmu::fmu::multibody;
use vehicle_fmu::fmu::sim::{self, TrackKinematics, VehicleMonitors, VehicleParams, WheelsetLoads};
use vehicle_fmu::train::TrainConfig;
use vehicle_fmu::vehicle::Train;

struct Args {
    out: PathBuf,
    config: Option<PathBuf>,
    params: VehicleParams,
    t0: f64,
    h: f64,
    steps: usize,
    amplitude: f64,
    wavelength: f64,
}

fn parse() -> Result<Args, String> {
    let mut it = std::env::args().skip(1);
    let out = it
        .next()
        .ok_or("usage: fmu_reference OUT.csv [key=value ...]")?;
    let mut a = Args {
        out: out.into(),
        config: None,
        params: VehicleParams {
            speed: 350.0 / 3.6,
            x0: -1.0,
            ..VehicleParams::default()
        },
        t0: 0.0,
        h: 2e-3,
        steps: 250,
        amplitude: 2e-3,
        wavelength: 20.0,
    };
    for kv in it {
        let (k, v) = kv
            .split_once('=')
            .ok_or_else(|| format!("argument `{kv}`: expected key=value"))?;
        let num = || {
            v.parse::<f64>()
                .map_err(|e| format!("argument `{k}` = `{v}`: {e}"))
        };
        match k {
            "config" => a.config = Some(v.into()),
            "method" => {
                a.params.contact_method = sim::parse_contact_method(v).map_err(|e| e.to_string())?
            }
            "speed" => a.params.speed = num()?,
            "x0" => a.params.x0 = num()?,
            "t0" => a.t0 = num()?,
            "h" => a.h = num()?,
            "steps" => a.steps = num()? as usize,
            "amplitude" => a.amplitude = num()?,
            "wavelength" => a.wavelength = num()?,
            "internal_step" => a.params.internal_step = num()?,
            _ => return Err(format!("unknown argument `{k}`")),
        }
    }
    Ok(a)
}

/// Same as the Rust glue test (vehicle-fmu/tests/fmu_multibody.rs).
fn track(a: &Args, x: f64) -> ([f64; 7], [f64; 7]) {
    let z0 = -1e-3;
    if x < 0.0 {
        return ([0.0, z0, 0.0, 0.0, 0.0, 0.0, 0.0], [0.0; 7]);
    }
    let v = a.params.speed;
    let kw = 2.0 * std::f64::consts::PI / a.wavelength;
    let (s, c) = (kw * x).sin_cos();
    let (y, dy, ddy) = (
        a.amplitude * s,
        a.amplitude * kw * c,
        -a.amplitude * kw * kw * s,
    );
    (
        [y, z0, 0.0, dy, v * dy, 0.0, 0.0],
        [v * dy, 0.0, 0.0, v * ddy, v * v * ddy, 0.0, 0.0],
    )
}

fn put(tk: &mut TrackKinematics, k: usize, f: &[f64; 7]) {
    tk.set(k, &track_interface::TrackKinematics::from_array(*f));
}

fn main() {
    let a = match parse() {
        Ok(a) => a,
        Err(e) => {
            eprintln!("fmu_reference: {e}");
            std::process::exit(2);
        }
    };
    let cfg = match &a.config {
        Some(p) => TrainConfig::from_file(p).unwrap_or_else(|e| {
            eprintln!("fmu_reference: {e}");
            std::process::exit(1)
        }),
        None => TrainConfig::ice3(),
    };
    let kk = cfg.wheelset_count();
    let iface = Interface::with_wheelsets(kk);
    let (info, vrs) = interface::table(&iface);
    let mut train = Train::new(cfg, multibody::settings(&a.params, a.t0)).unwrap_or_else(|e| {
        eprintln!("fmu_reference: {e}");
        std::process::exit(1)
    });
    let mut loads = WheelsetLoads::zeros(kk);
    let mut mon = VehicleMonitors {
        car: vec![[0.0; 2]; iface.cars()],
        wheel: vec![[0.0; vehicle_fmu::fmu::interface::WHEEL_MONITORS]; kk],
    };
    let mut value = TrackKinematics::zeros(kk);
    let mut slope = TrackKinematics::zeros(kk);

    // Columns: time, then per wheelset its 7 inputs and their 7 slopes, then every output by name.
    let names = |k: usize| {
        TRACK_QUANTITIES
            .iter()
            .map(move |q| variable_name(TRACK, k, q))
    };
    let mut header = vec!["time".to_string()];
    for k in 1..=kk {
        header.extend(names(k));
        header.extend(names(k).map(|n| format!("der({n})")));
    }
    let mut outputs: Vec<(u32, String)> = Vec::new();
    for k in 0..kk {
        for vr in vrs.io.wheelset.iter().map(|q| q[k]) {
            outputs.push((vr, info.variables[vr as usize].name.clone()));
        }
    }
    for c in &vrs.car_monitors {
        outputs.extend(
            c.iter()
                .map(|&vr| (vr, info.variables[vr as usize].name.clone())),
        );
    }
    for w in &vrs.wheel_monitors {
        outputs.extend(
            w.iter()
                .map(|&vr| (vr, info.variables[vr as usize].name.clone())),
        );
    }
    header.extend(outputs.iter().map(|(_, n)| n.clone()));
    let mut csv = header.join(",") + "\n";
    let mut row = |t: f64,
                   value: &TrackKinematics,
                   slope: &TrackKinematics,
                   loads: &WheelsetLoads,
                   mon: &VehicleMonitors| {
        let hex = |x: f64| format!("{:016x}", x.to_bits());
        let mut cells = vec![hex(t)];
        for k in 0..kk {
            for tk in [value, slope] {
                cells.extend(tk.get(k).to_array().map(hex));
            }
        }
        for k in 0..kk {
            cells.extend([loads.x[k], loads.fy[k], loads.fz[k], loads.mx[k]].map(hex));
        }
        for c in &mon.car {
            cells.extend(c.map(hex));
        }
        for w in &mon.wheel {
            cells.extend(w.map(hex));
        }
        let _ = writeln!(csv, "{}", cells.join(","));
    };

    // Initialisation: inputs at t0 (held), static equilibrium against them (as the FMU does).
    for k in 0..kk {
        let (v, _) = track(&a, train.wheelset_x(k + 1).expect("k in range"));
        put(&mut value, k, &v);
    }
    let zeros = TrackKinematics::zeros(kk);
    let fail = |e: String| -> ! {
        eprintln!("fmu_reference: {e}");
        std::process::exit(1)
    };
    multibody::set_inputs(&mut train, &value, &zeros).unwrap_or_else(|e| fail(e.to_string()));
    train.equilibrate().unwrap_or_else(|e| fail(e.to_string()));
    multibody::write_outputs(&train, &mut loads, &mut mon).unwrap_or_else(|e| fail(e.to_string()));
    row(a.t0, &value, &zeros, &loads, &mon);

    let start = std::time::Instant::now();
    for n in 0..a.steps {
        let t = a.t0 + n as f64 * a.h;
        for k in 0..kk {
            let (v, s) = track(&a, train.wheelset_x(k + 1).expect("k in range"));
            put(&mut value, k, &v);
            put(&mut slope, k, &s);
        }
        multibody::set_inputs(&mut train, &value, &slope).unwrap_or_else(|e| fail(e.to_string()));
        train.step(t, a.h).unwrap_or_else(|e| fail(e.to_string()));
        multibody::write_outputs(&train, &mut loads, &mut mon)
            .unwrap_or_else(|e| fail(e.to_string()));
        row(t + a.h, &value, &slope, &loads, &mon);
    }
    let wall = start.elapsed().as_secs_f64();
    std::fs::write(&a.out, csv).unwrap_or_else(|e| fail(format!("{}: {e}", a.out.display())));
    eprintln!(
        "fmu_reference: {} steps of {} wheelsets, {:.1} us per step (direct), wrote {}",
        a.steps,
        kk,
        1e6 * wall / a.steps.max(1) as f64,
        a.out.display()
    );
}
