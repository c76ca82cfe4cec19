"""viaduct's Rust master (`viaduct run`) against the fmpy-driven master (tests/fmpy_master.py) on
the same coupling: same scheme, same FMUs, the same numbers to round-off, the same iteration counts.

The binary is $VIADUCT_BIN, else <$CARGO_TARGET_DIR or target>/release/viaduct (scripts/test.sh
builds it with `cargo run --release -p master --bin viaduct -- pack`).
"""

import csv
import json
import os
import pathlib
import subprocess
import time

import pytest

from fmpy_master import Component, Master, Scheme
from test_fmpy_master import CONNECTIONS, IMPLICIT, PROJECT_VEHICLE, SPEED, X0
from thirdparty_fmus import guided_train_fmu, modal_bridge_fmu  # noqa: F401

REPO = pathlib.Path(__file__).resolve().parent.parent


def viaduct_bin():
    if os.environ.get("VIADUCT_BIN"):
        path = pathlib.Path(os.environ["VIADUCT_BIN"])
    else:
        target = pathlib.Path(os.environ.get("CARGO_TARGET_DIR", REPO / "target"))
        path = target / "release" / "viaduct"
    if not path.is_file():
        pytest.fail(f"{path} missing: build it with `cargo build --release -p master --bin viaduct` "
                    "(or set VIADUCT_BIN)")
    return str(path)


def coupling_file(vehicle, bridge, scheme, t_end, h, monitors, vehicle_params=None, bridge_params=None):
    """The coupling JSON for `viaduct run` that means what `scheme` means to fmpy_master."""
    accel = {"kind": "none"} if scheme.relaxation is None else \
        {"kind": "constant", "relaxation": scheme.relaxation}
    return {
        "name": "fmpy-cross-check",
        "time": {"start": 0.0, "stop": t_end, "step": h},
        "components": [
            {"name": "vehicle", "fmu": vehicle,
             "parameters": {"speed": SPEED, "x0": X0, **(vehicle_params or {})}},
            {"name": "bridge", "fmu": bridge, "parameters": dict(bridge_params or {})},
        ],
        "connections": [{"from": a, "to": b} for a, b in CONNECTIONS],
        "coupling": {
            "order": scheme.order, "mode": scheme.mode, "max_iterations": scheme.max_iterations,
            "on_max_iterations": scheme.on_max_iterations, "predictor": scheme.predictor,
            "interpolation": scheme.interpolation,
            "convergence": {"relative": scheme.relative, "absolute": scheme.absolute,
                            "absolute_by_field": scheme.absolute_by_field},
            "acceleration": accel,
        },
        "output": {"monitor": list(monitors)},
    }


def run_rust(tmp_path, vehicle, bridge, scheme, t_end, h, monitors, vehicle_params=None, bridge_params=None):
    scen = tmp_path / "coupling.json"
    scen.write_text(json.dumps(coupling_file(vehicle, bridge, scheme, t_end, h, monitors, vehicle_params,
                                             bridge_params), indent=1))
    out = tmp_path / "out"
    t0 = time.perf_counter()
    done = subprocess.run([viaduct_bin(), "run", str(scen), "--out", str(out), "--quiet"],
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    wall = time.perf_counter() - t0
    assert done.returncode == 0, f"viaduct run failed:\n{done.stdout}"
    with open(out / "timeseries.csv") as f:
        series = list(csv.DictReader(f))
    with open(out / "coupling.csv") as f:
        stats = list(csv.DictReader(f))
    summary = json.loads((out / "summary.json").read_text())
    return series, stats, summary, wall


def run_python(vehicle, bridge, scheme, t_end, h, monitors, vehicle_params=None):
    parts = [Component("vehicle", vehicle, {"speed": SPEED, "x0": X0, **(vehicle_params or {})}),
             Component("bridge", bridge)]
    m = Master(parts, CONNECTIONS, scheme, 0.0, h, t_end, monitors=monitors)
    try:
        t0 = time.perf_counter()
        rows = m.run()
        wall = time.perf_counter() - t0
        return m.monitor_names, rows, m.steps, wall
    finally:
        m.close()


def compare(tmp_path, vehicle, bridge, scheme, t_end, h, monitors, vehicle_params=None):
    """Both masters on one case; returns the largest difference relative to each column's scale."""
    series, stats, summary, _ = run_rust(tmp_path, vehicle, bridge, scheme, t_end, h, monitors,
                                         vehicle_params)
    names, rows, steps, _ = run_python(vehicle, bridge, scheme, t_end, h, monitors, vehicle_params)
    assert summary["completed"] is True
    assert len(series) == len(rows) and len(stats) == len(steps)
    assert [int(s["iterations"]) for s in stats] == [s["iterations"] for s in steps]
    worst = 0.0
    for j, name in enumerate(names):
        rust = [float(r[name]) for r in series]
        py = [r[j + 1] for r in rows]
        scale = max(max(abs(v) for v in py), 1e-300)
        worst = max(worst, max(abs(a - b) for a, b in zip(rust, py)) / scale)
    assert [float(r["time"]) for r in series] == [r[0] for r in rows]
    return worst


def test_rust_and_fmpy_masters_agree_on_the_project_fmus(tmp_path, vehicle_fmu, bridge_fmu):
    monitors = ["bridge.monitor.*", "vehicle.wheelset[*].Fz", "vehicle.monitor.car*"]
    worst = compare(tmp_path, vehicle_fmu, bridge_fmu, IMPLICIT, 0.02, 1e-3, monitors, PROJECT_VEHICLE)
    assert worst <= 1e-14


@pytest.mark.parametrize("scheme", [IMPLICIT, Scheme(mode="explicit")], ids=["implicit", "explicit"])
def test_rust_and_fmpy_masters_agree_on_a_third_party_vehicle_and_bridge(
        tmp_path, guided_train_fmu, modal_bridge_fmu, scheme):
    # A coupling with a real fixed point (the one-mode span under the guided train), by
    # configuration alone: both FMUs built by pythonfmu, not by this project's Rust code.
    monitors = ["bridge.monitor.*", "vehicle.wheelset[1].Fz", "vehicle.monitor.car1.az"]
    worst = compare(tmp_path, guided_train_fmu, modal_bridge_fmu, scheme, 0.03, 1e-3, monitors)
    assert worst <= 1e-12


def test_guided_train_on_the_project_bridge_by_configuration_alone(tmp_path, guided_train_fmu, bridge_fmu):
    monitors = ["vehicle.wheelset[*].Fz", "vehicle.monitor.car*"]
    series, stats, summary, _ = run_rust(tmp_path, guided_train_fmu, bridge_fmu, IMPLICIT, 0.02, 1e-3,
                                         monitors, bridge_params={"structure": "rigid"})
    assert summary["completed"] is True
    # Rigid track: static axle loads of the guided ICE 3 (15.5 t, cars 4–5 13.85 t; Goicolea 2014).
    assert float(series[-1]["vehicle.wheelset[1].Fz"]) == pytest.approx(-15500 * 9.81, rel=1e-12)
    assert float(series[-1]["vehicle.wheelset[13].Fz"]) == pytest.approx(-13850 * 9.81, rel=1e-12)


def run_moving_loads(tmp_path, bridge, x0_m, loads_n, t_end, h, monitors):
    """viaduct's built-in moving-load source (paper scenario 1) on `bridge`: constant axle loads."""
    scen = {
        "name": "moving-loads-reference",
        "time": {"start": 0.0, "stop": t_end, "step": h},
        "components": [
            {"name": "loads", "source": "moving_loads", "speed_kmh": SPEED * 3.6, "x0_m": x0_m,
             "axle_load_n": loads_n},
            {"name": "bridge", "fmu": bridge},
        ],
        "connections": [{"from": f"loads.wheelset[k].{q}", "to": f"bridge.wheelset[k].{q}"}
                        for q in ("x", "Fy", "Fz", "Mx")],
        "coupling": {"order": "gauss-seidel", "mode": "explicit", "predictor": 0},
        "output": {"monitor": list(monitors)},
    }
    path = tmp_path / "moving-loads.json"
    path.write_text(json.dumps(scen, indent=1))
    out = tmp_path / "moving-loads-out"
    done = subprocess.run([viaduct_bin(), "run", str(path), "--out", str(out), "--quiet"],
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    assert done.returncode == 0, f"viaduct run failed:\n{done.stdout}"
    with open(out / "timeseries.csv") as f:
        return list(csv.DictReader(f))


def test_guided_train_tends_to_the_moving_loads_as_its_suspension_softens(tmp_path, guided_train_fmu,
                                                                          bridge_fmu):
    # Issue 9: a perfectly guided train on this project's FE bridge, coupled by configuration
    # alone, against the moving-load response of the same axle loads. The guided train loads the
    # track with its static weight plus the inertia of what follows the deck's motion: the
    # unsprung masses always, the carbodies through the secondary suspension. As the suspension
    # softens the carbodies decouple and the coupled response tends to the moving loads; what is
    # left is the (small) unsprung inertia. Deck vertical displacement at midspan of span 1, where
    # the train stands from t = 0 (x0 = 30 m) and rolls on at 80 m/s.
    t_end, h = 0.3, 1e-3
    point = "bridge.monitor.span1_mid.uz"
    soft = {k: 1e-3 for k in ("kz_secondary", "cz_secondary", "ky_secondary", "cy_secondary")}
    runs = {}
    for name, params in (("nominal", {}), ("soft", soft)):
        d = tmp_path / name
        d.mkdir()
        if params:
            # scale the shipped suspension (tests/thirdparty/guided_train.json) by 1e-3
            base = {"kz_secondary": 700000.0, "cz_secondary": 40000.0, "ky_secondary": 320000.0,
                    "cy_secondary": 64000.0}
            params = {k: base[k] * params[k] for k in params}
        series, _, summary, _ = run_rust(d, guided_train_fmu, bridge_fmu, IMPLICIT, t_end, h,
                                         [point, "vehicle.wheelset[*].x", "vehicle.wheelset[*].Fz"],
                                         vehicle_params=params)
        assert summary["completed"] is True
        runs[name] = series
    first = runs["nominal"][0]
    k_total = sum(1 for c in first if c.startswith("vehicle.wheelset[") and c.endswith("].x"))
    x0_m = [float(first[f"vehicle.wheelset[{k}].x"]) for k in range(1, k_total + 1)]
    loads = [-float(first[f"vehicle.wheelset[{k}].Fz"]) for k in range(1, k_total + 1)]
    assert x0_m[0] == pytest.approx(X0)
    ref = run_moving_loads(tmp_path, bridge_fmu, x0_m, loads, t_end, h, [point])
    uz_ref = [float(r[point]) for r in ref]
    scale = max(abs(v) for v in uz_ref)
    assert scale > 1e-4  # the train's weight deflects span 1 measurably (> 0.1 mm)

    def error(series):
        assert len(series) == len(ref)
        return max(abs(float(a[point]) - b) for a, b in zip(series, uz_ref)) / scale

    e_nominal, e_soft = error(runs["nominal"]), error(runs["soft"])
    print(f"max |uz - uz_moving_loads| / max |uz_moving_loads|: nominal {e_nominal:.3e}, "
          f"soft {e_soft:.3e}")
    # Both are close to the moving loads (the deck barely accelerates), and softening the
    # suspension brings the coupled response closer still.
    assert e_nominal < 0.05
    assert e_soft < e_nominal
