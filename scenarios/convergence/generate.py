#!/usr/bin/env python3
"""Write the short case of the convergence study (docs/convergence.md):

- one-car.json: the shipped ICE 3 (vehicle-fmu/resources/ice3.json) with only its first car;
- short-3span-one-car.json: that car at 350 km/h over the three-span test bridge
  (bridge-fmu/resources/test-3span.json, full FE) with ERRI B176 low irregularities, 0.4 s from
  x0 = -5 m, implicit Gauss-Seidel with Aitken at a tight tolerance.

The partitioned runs need FMUs packed for one car and the 3-span bridge's monitor points:
    viaduct pack --out target/fmu-3span --wheelsets 4 --bridge bridge-fmu/resources/test-3span.json
Run from the repository root: python3 scenarios/convergence/generate.py
"""
import json
import pathlib

here = pathlib.Path(__file__).resolve().parent
root = here.parent.parent
train = json.loads((root / "vehicle-fmu/resources/ice3.json").read_text())
train["cars"] = [train["cars"][0]]
(here / "one-car.json").write_text(json.dumps(train, indent=2) + "\n")

fields = ["x", "Fy", "Fz", "Mx"]
track = ["y", "z", "rx", "rz", "vy", "vz", "wx"]
connections = [{"from": f"vehicle.wheelset[k].{q}", "to": f"bridge.wheelset[k].{q}"} for q in fields]
connections += [{"from": f"bridge.track[k].{q}", "to": f"vehicle.track[k].{q}"} for q in track]
scenario = {
    "name": "short-3span-one-car",
    "description": "Short case of the convergence study (docs/convergence.md): one ICE 3 car at "
    "350 km/h over the three-span test bridge, ERRI B176 low irregularities",
    "speed_kmh": 350,
    "time": {"start": 0.0, "stop": 0.4, "step": 0.001},
    "components": [
        {"name": "vehicle", "fmu": "../../target/fmu-3span/vehicle.fmu",
         "parameters": {"config": "one-car.json", "speed": 350 / 3.6, "x0": -5.0}},
        {"name": "bridge", "fmu": "../../target/fmu-3span/bridge.fmu",
         "parameters": {"config": "test-3span.json", "irregularity": "erri-b176-low.json"}},
    ],
    "connections": connections,
    "coupling": {"mode": "implicit", "order": "gauss-seidel", "max_iterations": 60,
                 "convergence": {"relative": 1e-10, "absolute": 1e-14},
                 "acceleration": {"kind": "aitken"}},
    "sequence": ["vehicle", "bridge"],
}
(here / "short-3span-one-car.json").write_text(json.dumps(scenario, indent=2) + "\n")
