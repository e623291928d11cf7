#!/usr/bin/env bash
# The test command: set-up (SUMO into .venv when missing), then the whole test suite,
# whose integration tests start real `sumo` processes.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
scripts/setup.sh
cargo test --locked "$@"
