#!/usr/bin/env bash
# The test command: set-up (SUMO and the Python package into .venv when missing), then
# the whole test suite, whose integration tests start real `sumo` processes, then the
# Python package's tests (pytest).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
scripts/setup.sh
cargo test --locked "$@"
# The Python package's tests (python/tests): the Gymnasium environment, evaluate(),
# datasets and weights; the comparisons with the command line use the binary cargo
# test has just built.
# (`cargo test` builds the binary for the integration tests; `--no-run` makes sure of it
# when a filter skipped them. `cargo build --bin` would build it again: without the
# dev-dependencies, several crates resolve other features.)
cargo test --locked --no-run --test integration
TAT_SUMO_BIN="${CARGO_TARGET_DIR:-$root/target}/debug/tat-sumo" .venv/bin/python -m pytest -q python/tests
