#!/usr/bin/env bash
# The project's whole test suite: formatting, lints, Rust tests (built with the release profile, so
# they reuse the optimised build of scripts/main.sh), then the packed FMUs through fmpy with pytest.
# This is the command README.md gives and .ci/run calls.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh

echo "== cargo fmt --check"
cargo fmt --all -- --check
echo "== cargo clippy"
# With the release profile, clippy reuses the build scripts and proc-macros of the release build
# (bindgen for the fmi crate among them) instead of compiling them again for the dev profile:
# measured after scripts/main.sh on a fresh clone, 76 s against 258 s.
cargo clippy --release --workspace --all-targets -- -D warnings
echo "== cargo build --release (viaduct with the embedded FMU libraries)"
# Before the tests: the install-then-pack test installs this build (master/tests/install_pack.rs).
cargo build --release -p master
echo "== cargo test"
cargo test --workspace --release
echo "== viaduct pack"
cargo run --release -q -p master --bin viaduct -- pack --out target/fmu
echo "== pytest (fmpy harness)"
VIADUCT_FMU_DIR="$PWD/target/fmu" .venv/bin/python -m pytest -q tests
