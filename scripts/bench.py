"""Benchmarks of the coupled Las Piedras case, run back to back (called by scripts/bench.sh).

Runs, from one scenario file (default: the main job, scenario 3b at 350 km/h):
  main        the scenario as it is (partitioned, full FE bridge);
  modal       the same with the bridge parameter structure = modal;
  monolithic  the same with "solver": "monolithic" (no FMI, one Newton solve per step), at the
              monolithic solver's default tolerance (relative 1e-10 on the loads);
  monolithic-matched  the same at the partitioned scheme's own tolerance on the loads (the
              scenario's convergence.relative and its absolute tolerance on wheelset[k].Fy|Fz|Mx),
              so that the two solves are compared at equal accuracy;
  isolated    (--isolation) the main job with every FMU in a child process;
  one-thread  (--one-thread) the main job with the vehicle's cars stepped on one thread;
  rust-window / fmpy-window  the Rust master and the fmpy-driven master (tests/fmpy_master.py)
              on the first --fmpy-window seconds, both with the same scheme: the scenario's,
              with constant relaxation (the acceleration fmpy_master implements) instead of
              IQN-ILS, so that the two do the same FMU calls and their ratio is the masters' cost.
Prints one table (wall, real-time factor, iterations per step, time in the FMUs and in the
master during the steps, the processor time of the run (user + system, all threads: less
sensitive to other load than the wall time), and the rest: loading, instantiating and initialising the FMUs, writing
results), the ratios between the runs, and the load average before and after.

With --repeat N the variants run in turn N times and each row is the run of median wall time
(the walls of all rounds are printed below the table): this host's speed drifts by tens of per cent
within minutes, which a single sequence of runs mistakes for differences between the variants.

Every variant is written as a coupling file to <out>/scenarios/ with absolute FMU paths; every
run's outputs go to <out>/<variant>/ (summary.json, timeseries.csv, ...).
"""

import argparse
import copy
import json
import os
import pathlib
import resource
import subprocess
import sys
import time

REPO = pathlib.Path(__file__).resolve().parent.parent


def peaks_against_main(out, others):
    """Largest relative difference of the monitored peaks (summary.json monitors_max_abs) of each
    run in `others` against the main run, and the monitor where it occurs."""
    main = out / "main" / "summary.json"
    if not main.is_file():
        return
    ref = json.loads(main.read_text())["monitors_max_abs"]
    for name in others:
        f = out / name / "summary.json"
        if not f.is_file():
            continue
        got = json.loads(f.read_text())["monitors_max_abs"]
        worst, where = 0.0, "-"
        for k, v in ref.items():
            if k in got and isinstance(v, (int, float)) and abs(v) > 0:
                d = abs(got[k] - v) / abs(v)
                if d > worst:
                    worst, where = d, k
        print(f"  peaks of {name} against main: largest relative difference {worst:.2e} ({where}, "
              f"over {len(ref)} monitors)")


def load_average():
    with open("/proc/loadavg") as f:
        return " ".join(f.read().split()[:3])


def absolute(scenario, path):
    """The scenario with every FMU path and every string parameter naming a file next to it made
    absolute (docs/coupling.md: such parameters are passed as absolute paths anyway)."""
    base = path.parent
    s = copy.deepcopy(scenario)
    for c in s.get("components", []):
        if "fmu" in c:
            c["fmu"] = str((base / c["fmu"]).resolve())
        for key in ("file",):
            if key in c and (base / c[key]).is_file():
                c[key] = str((base / c[key]).resolve())
        for k, v in c.get("parameters", {}).items():
            if isinstance(v, str) and (base / v).is_file():
                c["parameters"][k] = str((base / v).resolve())
    return s


def component(s, name):
    return next(c for c in s["components"] if c["name"] == name)


def run_rust(viaduct, scenario_file, out, extra=(), env=None):
    t0 = time.perf_counter()
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    done = subprocess.run([viaduct, "run", str(scenario_file), "--out", str(out), "--quiet", *extra],
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                          env={**os.environ, **(env or {})})
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    if done.returncode != 0:
        sys.exit(f"bench: viaduct run {scenario_file} failed:\n{done.stdout}")
    summary = json.loads((out / "summary.json").read_text())
    st = summary["coupling_stats"]
    return {
        "simulated": summary["t_end_s"] - 0.0,
        "wall": wall,
        "cpu": cpu,
        "iterations": st["iterations_mean"],
        "fmus": st["wall_participants_s"],
        "master": st["wall_master_s"],
    }


def run_fmpy(s, t_end, relaxation):
    sys.path.insert(0, str(REPO / "tests"))
    from fmpy_master import Component, Master, Scheme

    cp = s["coupling"]
    conv = cp["convergence"]
    scheme = Scheme(order=cp["order"], mode=cp["mode"], max_iterations=cp["max_iterations"],
                    on_max_iterations=cp["on_max_iterations"], predictor=cp["predictor"],
                    interpolation=cp["interpolation"], relative=conv["relative"],
                    absolute=conv.get("absolute", 0.0),
                    absolute_by_field=conv.get("absolute_by_field", {}), relaxation=relaxation)
    order = s.get("sequence") or [c["name"] for c in s["components"]]
    t_start = time.perf_counter()
    cpu_start = time.process_time()
    parts = [Component(n, component(s, n)["fmu"], component(s, n).get("parameters", {})) for n in order]
    conns = [(c["from"], c["to"]) for c in s["connections"]]
    m = Master(parts, conns, scheme, s["time"]["start"], s["time"]["step"], t_end,
               monitors=["bridge.monitor.*", "vehicle.monitor.*"])
    try:
        m.run()
    finally:
        m.close()
    wall = time.perf_counter() - t_start
    cpu = time.process_time() - cpu_start
    steps = m.steps
    fmus = sum(x["wall_participants_s"] for x in steps)
    stepping = sum(x["wall_step_s"] for x in steps)
    return {
        "simulated": t_end - s["time"]["start"],
        "wall": wall,
        "cpu": cpu,
        "iterations": sum(x["iterations"] for x in steps) / max(len(steps), 1),
        "fmus": fmus,
        "master": stepping - fmus,
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--viaduct", default=str(REPO / "target/release/viaduct"))
    ap.add_argument("--scenario", default=str(REPO / "scenarios/las-piedras/coupled-irregular-350.json"))
    ap.add_argument("--out", default=str(REPO / "out/bench"))
    ap.add_argument("--isolation", action="store_true", help="also run the main job with --isolation process")
    ap.add_argument("--one-thread", action="store_true",
                    help="also run the main job with the vehicle's cars on one thread (VIADUCT_VEHICLE_THREADS=1)")
    ap.add_argument("--fmpy-window", type=float, default=1.0,
                    help="simulated seconds of the Rust-vs-fmpy comparison (0: skip it), s")
    ap.add_argument("--relaxation", type=float, default=0.5,
                    help="constant relaxation of the Rust-vs-fmpy comparison")
    ap.add_argument("--repeat", type=int, default=1,
                    help="run the variants in turn this many times; each is reported by its median-wall run")
    ap.add_argument("--only", default="", help="comma-separated subset of main,modal,monolithic,monolithic-matched,isolated,fmpy")
    a = ap.parse_args()

    path = pathlib.Path(a.scenario).resolve()
    base = absolute(json.loads(path.read_text()), path)
    out = pathlib.Path(a.out)
    (out / "scenarios").mkdir(parents=True, exist_ok=True)

    variants = {"main": base}
    modal = copy.deepcopy(base)
    component(modal, "bridge").setdefault("parameters", {})["structure"] = "modal"
    modal["name"] = base["name"] + "-modal"
    variants["modal"] = modal
    mono = copy.deepcopy(base)
    mono["solver"] = "monolithic"
    mono["name"] = base["name"] + "-monolithic"
    variants["monolithic"] = mono
    conv = base["coupling"].get("convergence", {})
    by_field = conv.get("absolute_by_field", {})
    load_abs = [by_field[f] for f in ("wheelset[k].Fy", "wheelset[k].Fz", "wheelset[k].Mx") if f in by_field]
    matched = copy.deepcopy(mono)
    matched["monolithic"] = {"relative": conv.get("relative", 1e-5),
                             "absolute": max(load_abs) if load_abs else conv.get("absolute", 1e-6)}
    matched["name"] = base["name"] + "-monolithic-matched"
    variants["monolithic-matched"] = matched
    window = copy.deepcopy(base)
    window["time"]["stop"] = window["time"]["start"] + a.fmpy_window
    window["coupling"]["acceleration"] = {"kind": "constant", "relaxation": a.relaxation}
    window["name"] = base["name"] + "-window"
    variants["window"] = window

    only = set(a.only.split(",")) if a.only else {"main", "modal", "monolithic", "monolithic-matched", "isolated", "fmpy"}
    if not a.isolation:
        only.discard("isolated")
    if a.one_thread:
        only.add("one-thread")
    if a.fmpy_window <= 0:
        only.discard("fmpy")

    files = {}
    for k, s in variants.items():
        files[k] = out / "scenarios" / f"{k}.json"
        files[k].write_text(json.dumps(s, indent=1))

    load_before = load_average()

    def one_round():
        rows = []
        if "main" in only:
            rows.append(("main (full FE, partitioned)", run_rust(a.viaduct, files["main"], out / "main")))
        if "modal" in only:
            rows.append(("modal bridge", run_rust(a.viaduct, files["modal"], out / "modal")))
        if "monolithic" in only:
            rows.append(("monolithic", run_rust(a.viaduct, files["monolithic"], out / "monolithic")))
        if "monolithic-matched" in only:
            rows.append(("monolithic, partitioned tolerance",
                         run_rust(a.viaduct, files["monolithic-matched"], out / "monolithic-matched")))
        if "one-thread" in only:
            rows.append(("main, vehicle on one thread", run_rust(a.viaduct, files["main"], out / "one-thread",
                                                                env={"VIADUCT_VEHICLE_THREADS": "1"})))
        if "isolated" in only:
            rows.append(("main, --isolation process",
                         run_rust(a.viaduct, files["main"], out / "isolated", ["--isolation", "process"])))
        if "fmpy" in only:
            rows.append((f"Rust master, {a.fmpy_window:g} s, ω = {a.relaxation:g}",
                         run_rust(a.viaduct, files["window"], out / "window")))
            rows.append((f"fmpy master, {a.fmpy_window:g} s, ω = {a.relaxation:g}",
                         run_fmpy(window, window["time"]["stop"], a.relaxation)))
        return rows

    # The host's speed drifts by tens of per cent within minutes: with --repeat N the variants run
    # in turn N times and each is reported by its run of median wall time.
    rounds = [one_round() for _ in range(max(a.repeat, 1))]
    rows = []
    for i, (name, _) in enumerate(rounds[0]):
        runs = sorted((r[i][1] for r in rounds), key=lambda r: r["wall"])
        median = runs[len(runs) // 2]
        rows.append((name, {**median, "walls": [r[i][1]["wall"] for r in rounds]}))
    load_after = load_average()

    print(f"\nscenario {path.relative_to(REPO) if path.is_relative_to(REPO) else path}  "
          f"(load average before {load_before}, after {load_after}; {os.cpu_count()} cores)")
    head = f"{'run':<34} {'simulated s':>11} {'wall s':>8} {'CPU s':>7} {'RTF':>6} {'it/step':>8} {'FMUs s':>8} {'master s':>9} {'master %':>9} {'other s':>8}"
    print(head)
    print("-" * len(head))
    for name, r in rows:
        rtf = r["wall"] / r["simulated"]
        share = 100.0 * r["master"] / max(r["fmus"] + r["master"], 1e-300)
        print(f"{name:<34} {r['simulated']:>11.3f} {r['wall']:>8.2f} {r['cpu']:>7.2f} {rtf:>6.3f} {r['iterations']:>8.3f} "
              f"{r['fmus']:>8.2f} {r['master']:>9.3f} {share:>8.1f}% {r['wall'] - r['fmus'] - r['master']:>8.2f}")
    if a.repeat > 1:
        print(f"(median of {a.repeat} rounds; walls per round: " + "; ".join(
            f"{n.split(',')[0]} " + " ".join(f"{w:.2f}" for w in r["walls"]) for n, r in rows) + ")")
    by = dict(rows)

    def ratio(label, a_name, b_name):
        if a_name in by and b_name in by:
            print(f"  {label:<52} {by[a_name]['wall'] / by[b_name]['wall']:.3f}")

    print("\nratios of wall time:")
    ratio("main / modal", "main (full FE, partitioned)", "modal bridge")
    ratio("monolithic / main", "monolithic", "main (full FE, partitioned)")
    ratio("monolithic at the partitioned tolerance / main", "monolithic, partitioned tolerance",
          "main (full FE, partitioned)")
    peaks_against_main(out, [d for d in ("monolithic", "monolithic-matched") if d in only])
    ratio("isolated / main", "main, --isolation process", "main (full FE, partitioned)")
    ratio("vehicle on one thread / main", "main, vehicle on one thread", "main (full FE, partitioned)")
    names = [n for n, _ in rows]
    rust_w = next((n for n in names if n.startswith("Rust master")), None)
    fmpy_w = next((n for n in names if n.startswith("fmpy master")), None)
    ratio("fmpy master / Rust master (same window and scheme)", fmpy_w, rust_w)
    if rust_w and fmpy_w:
        mr, mf = by[rust_w]["master"], by[fmpy_w]["master"]
        if mr > 0:
            print(f"  {'master own time: fmpy / Rust':<52} {mf / mr:.1f}")
    results = {n: {**r, "rtf": r["wall"] / r["simulated"]} for n, r in rows}
    (out / "bench.json").write_text(json.dumps({"load_before": load_before, "load_after": load_after,
                                                "runs": results}, indent=1))
    print(f"\n(written {out / 'bench.json'})")


if __name__ == "__main__":
    main()
