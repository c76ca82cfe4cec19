//! The vehicle FMU glue (`VehicleFmu` driven through fmi2-slave's `Instance`, the layer under the C
//! API) against the multibody `Train` called directly: a one-car ICE 3 on rigid track with a
//! prescribed lateral irregularity must give the same outputs, bit for bit, and a derailment must
//! come back as fmi2Error naming car, wheelset and time.

use std::path::{Path, PathBuf};

use fmi2_slave::instance::Instance;
use fmi2_slave::{PackedInterface, Status};
use vehicle_fmu::fmu::interface::{self, Interface, Vrs};
use vehicle_fmu::fmu::multibody;
use vehicle_fmu::fmu::sim::VehicleParams;
use vehicle_fmu::fmu::VehicleFmu;
use vehicle_fmu::train::TrainConfig;
use vehicle_fmu::vehicle::{TrackKinematics, Train};

/// A resources directory for K = 4 with the shipped ICE 3 cut to its first car.
fn one_car_resources(tag: &str) -> PathBuf {
    one_car_resources_with(tag, true)
}

/// As [`one_car_resources`], optionally without the train's track layer (rigid rails on the base).
fn one_car_resources_with(tag: &str, track_layer: bool) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("vehicle-wire-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(root.join("resources/ice3.json")).unwrap();
    let mut train: serde_json::Value = serde_json::from_str(&text).unwrap();
    let first = train["cars"][0].clone();
    train["cars"] = serde_json::json!([first]);
    if !track_layer {
        train.as_object_mut().unwrap().remove("track_layer");
    }
    std::fs::write(
        dir.join("one-car.json"),
        serde_json::to_string_pretty(&train).unwrap(),
    )
    .unwrap();
    std::fs::write(
        dir.join(Interface::FILE),
        Interface::with_wheelsets(4).to_json(),
    )
    .unwrap();
    dir
}

/// The prescribed track seen by a point moving at `speed` (value and time slope): rigid track lowered
/// by `z0` everywhere, with a lateral alignment y(x) = a sin(2π x / λ) from x = 0 on (straight
/// before, so that the train starts in its static equilibrium on straight track: a lateral offset
/// at t0 is not solvable statically, see the report of helper vehicle-wire).
fn sinusoid(a: f64, wavelength: f64, speed: f64, x: f64) -> (TrackKinematics, TrackKinematics) {
    let z0 = -1e-3;
    if x < 0.0 {
        let value = TrackKinematics {
            z: z0,
            ..Default::default()
        };
        return (value, TrackKinematics::default());
    }
    let kw = 2.0 * std::f64::consts::PI / wavelength;
    let (s, c) = (kw * x).sin_cos();
    let (y, dy, ddy) = (a * s, a * kw * c, -a * kw * kw * s);
    let value = TrackKinematics {
        y,
        z: z0,
        rz: dy,
        vy: speed * dy,
        ..Default::default()
    };
    let slope = TrackKinematics {
        y: speed * dy,
        rz: speed * ddy,
        vy: speed * speed * ddy,
        ..Default::default()
    };
    (value, slope)
}

fn fields(t: &TrackKinematics) -> [f64; 7] {
    t.to_array()
}

fn input_vrs(v: &Vrs, k: usize) -> [u32; 7] {
    std::array::from_fn(|f| v.io.track[f][k])
}

/// Every output of the FMU, in table order: x, Fy, Fz, Mx per wheelset, then the monitors.
fn output_vrs(v: &Vrs) -> Vec<u32> {
    let mut out = Vec::new();
    for k in 0..v.io.wheelset[0].len() {
        out.extend(v.io.wheelset.iter().map(|q| q[k]));
    }
    for c in &v.car_monitors {
        out.extend(c);
    }
    for w in &v.wheel_monitors {
        out.extend(w);
    }
    out
}

/// The same quantities from the train itself.
fn train_outputs(train: &Train) -> Vec<f64> {
    let mut out = Vec::new();
    for k in 1..=train.wheelset_count() {
        let o = train.wheelset_output(k).unwrap();
        out.extend([o.x, o.fy, o.fz, o.mx]);
    }
    for c in 0..train.cars().len() {
        let (ay, az) = train.carbody_acceleration(c).unwrap();
        out.extend([ay, az]);
    }
    for k in 1..=train.wheelset_count() {
        let m = train.wheelset_monitor(k).unwrap();
        out.extend([
            m.y[0],
            m.y[1],
            m.q[0],
            m.q[1],
            m.y_over_q[0],
            m.y_over_q[1],
            m.sum_y,
            m.dy,
        ]);
    }
    out
}

struct Run {
    speed: f64,
    x0: f64,
    t0: f64,
    h: f64,
    steps: usize,
    amplitude: f64,
    wavelength: f64,
}

fn new_instance(
    res: &Path,
    run: &Run,
    vrs: &Vrs,
    log: Option<fmi2_slave::instance::LogSink>,
) -> Instance<VehicleFmu> {
    let (info, _) = interface::table(&Interface::with_wheelsets(4));
    let mut inst =
        Instance::<VehicleFmu>::new("v", &info.guid(), Some(res.to_path_buf()), false, log)
            .unwrap();
    assert_eq!(inst.setup_experiment(None, run.t0, None), Status::Ok);
    assert_eq!(inst.enter_initialization_mode(), Status::Ok);
    assert_eq!(
        inst.set_string(&[vrs.config], &["one-car.json"]),
        Status::Ok
    );
    assert_eq!(
        inst.set_real(&[vrs.speed, vrs.x0], &[run.speed, run.x0]),
        Status::Ok
    );
    inst
}

fn get(inst: &mut Instance<VehicleFmu>, vrs: &[u32]) -> Vec<f64> {
    let mut out = vec![0.0; vrs.len()];
    assert_eq!(inst.get_real(vrs, &mut out), Status::Ok);
    out
}

/// Set the irregularity under each wheelset at its current position (value and slope).
fn feed(inst: &mut Instance<VehicleFmu>, vrs: &Vrs, run: &Run, with_slope: bool) {
    let x = get(inst, &vrs.io.wheelset[0]);
    for (k, &xk) in x.iter().enumerate() {
        let (value, slope) = sinusoid(run.amplitude, run.wavelength, run.speed, xk);
        let ins = input_vrs(vrs, k);
        assert_eq!(inst.set_real(&ins, &fields(&value)), Status::Ok);
        if with_slope {
            assert_eq!(
                inst.set_real_input_derivatives(&ins, &[1; 7], &fields(&slope)),
                Status::Ok
            );
        }
    }
}

fn bits(v: &[f64]) -> Vec<u64> {
    v.iter().map(|x| x.to_bits()).collect()
}

#[test]
fn fmu_outputs_equal_the_train_called_directly_bit_for_bit() {
    let res = one_car_resources("bits");
    let (_, vrs) = interface::table(&Interface::with_wheelsets(4));
    let outs = output_vrs(&vrs);
    // 2 mm, 20 m lateral alignment sinusoid at 350 km/h (the paper's speed), 0.2 s of running,
    // communication step 2 ms = two internal steps of 1 ms; the front wheelset starts 1 m before it.
    let run = Run {
        speed: 350.0 / 3.6,
        x0: -1.0,
        t0: 0.5,
        h: 2e-3,
        steps: 100,
        amplitude: 2e-3,
        wavelength: 20.0,
    };

    // The library: same file, same settings as the FMU's start values.
    let params = VehicleParams {
        speed: run.speed,
        x0: run.x0,
        ..VehicleParams::default()
    };
    let cfg = TrainConfig::from_file(&res.join("one-car.json")).unwrap();
    let mut train = Train::new(cfg, multibody::settings(&params, run.t0)).unwrap();
    let at = |train: &Train, k: usize| {
        let x = train.wheelset_x(k).unwrap();
        sinusoid(run.amplitude, run.wavelength, run.speed, x)
    };
    for k in 1..=4 {
        let (value, _) = at(&train, k);
        train
            .set_track_input(k, value, TrackKinematics::default())
            .unwrap();
    }
    train.equilibrate().unwrap();

    let mut inst = new_instance(&res, &run, &vrs, None);
    // Inputs at t0 during initialisation (no slopes: the static problem is solved against them).
    // The wheelset positions are known before initialisation: x0 minus the offsets.
    for k in 0..4 {
        let x = train.wheelset_x(k + 1).unwrap();
        let (value, _) = sinusoid(run.amplitude, run.wavelength, run.speed, x);
        assert_eq!(
            inst.set_real(&input_vrs(&vrs, k), &fields(&value)),
            Status::Ok
        );
    }
    assert_eq!(inst.exit_initialization_mode(), Status::Ok);
    assert_eq!(bits(&get(&mut inst, &outs)), bits(&train_outputs(&train)));
    // Static equilibrium on the lowered track: the axle load of the end car, a quarter of
    // 47.8 t + 2 × 3.5 t + 4 × 1.8 t = 15.5 t (resources/ice3.json, Goicolea 2014).
    let fz1 = get(&mut inst, &[vrs.io.wheelset[2][0]])[0];
    assert!(
        (fz1 / (-15_500.0 * 9.81) - 1.0).abs() < 1e-9,
        "Fz1 = {fz1} N"
    );

    let mut max_fy: f64 = 0.0;
    for n in 0..run.steps {
        let t = run.t0 + n as f64 * run.h;
        for k in 1..=4 {
            let (value, slope) = at(&train, k);
            train.set_track_input(k, value, slope).unwrap();
        }
        train.step(t, run.h).unwrap();
        feed(&mut inst, &vrs, &run, true);
        assert_eq!(inst.do_step(t, run.h), Status::Ok, "step {n}");
        let fmu = get(&mut inst, &outs);
        assert_eq!(
            bits(&fmu),
            bits(&train_outputs(&train)),
            "step {n}, t = {t}"
        );
        max_fy = train
            .wheelset_output(1)
            .map(|o| max_fy.max(o.fy.abs()))
            .unwrap();
    }
    // The irregularity did load the track laterally (the comparison is not between zeros), and
    // the positions moved at the speed: x1 = x0 + v (t − t0).
    assert!(max_fy > 1000.0, "max |Fy| of wheelset 1 = {max_fy} N");
    let x1 = get(&mut inst, &[vrs.io.wheelset[0][0]])[0];
    let expected = run.x0 + run.speed * (run.steps as f64 * run.h);
    assert!((x1 - expected).abs() < 1e-9, "{x1} vs {expected}");
}

#[test]
fn derailment_is_an_fmi_error_naming_car_wheelset_and_time() {
    // Rigid rails: the track under the wheel itself jumps (a layer would follow with its inertia).
    let res = one_car_resources_with("derail", false);
    let (_, vrs) = interface::table(&Interface::with_wheelsets(4));
    let run = Run {
        speed: 80.0,
        x0: 0.0,
        t0: 0.0,
        h: 1e-3,
        steps: 1,
        amplitude: 0.0,
        wavelength: 20.0,
    };
    let log = std::rc::Rc::new(std::cell::RefCell::new(Vec::<String>::new()));
    let sink = log.clone();
    let mut inst = new_instance(
        &res,
        &run,
        &vrs,
        Some(Box::new(move |_, _, msg: &str| {
            sink.borrow_mut().push(msg.to_string())
        })),
    );
    assert_eq!(inst.exit_initialization_mode(), Status::Ok);
    // The track under wheelset 3 jumps 0.2 m sideways: far outside any tabulated lateral shift.
    assert_eq!(inst.set_real(&[vrs.io.track[0][2]], &[0.2]), Status::Ok);
    assert_eq!(inst.do_step(0.0, run.h), Status::Error);
    let text = log.borrow().join("\n");
    // The train's message (VehicleError::Contact) names car, wheelset and time.
    assert!(text.contains("car1"), "{text}");
    assert!(text.contains("wheelset 3"), "{text}");
    assert!(text.contains("t = 0.001"), "{text}");
}
