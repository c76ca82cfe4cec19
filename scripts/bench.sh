#!/usr/bin/env bash
# Benchmarks (README "Benchmarks"): builds viaduct once (reusing the release build of
# scripts/main.sh), packs the FMUs, then runs back to back on the main job's case the partitioned
# full-FE run, the modal-bridge variant, the monolithic solve and the Rust and fmpy-driven masters
# on an equal window, and prints one table with the load average. Options (scripts/bench.py):
#   --repeat N           run the variants in turn N times, report each by its median-wall run
#   --isolation          also the main job with --isolation process (the isolation overhead)
#   --one-thread         also the main job with the vehicle's cars on one thread
#   --fmpy-window S      simulated seconds of the Rust-vs-fmpy comparison (default 1; 0 skips it)
#   --scenario FILE      another coupling file (default scenarios/las-piedras/coupled-irregular-350.json)
#   --only LIST          a subset of main,modal,monolithic,monolithic-matched,isolated,fmpy
#   --out DIR            where the variants and their outputs go (default out/bench)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
echo "== cargo build --release -p master"
cargo build --release -p master
target/release/viaduct pack --out target/fmu
echo "== benchmarks (load average: $(cut -d' ' -f1-3 /proc/loadavg))"
.venv/bin/python scripts/bench.py "$@"
