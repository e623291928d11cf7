#!/usr/bin/env bash
# Set-up for a fresh machine: makes sure a SUMO >= 1.28 can be found, that the
# project's .venv holds the Python packages the comparison tests and benchmarks use,
# and that it holds the project's own Python package (tat_sumo), built from this
# checkout.
#
# SUMO is looked for as tat-sumo itself looks for it: $SUMO_HOME/bin, PATH, .venv.
# When none of version >= 1.28 is found, PyPI's eclipse-sumo==1.28.0 (sumo, netconvert,
# netgenerate and the tools, no apt needed) is installed into .venv. traci, sumolib and
# libsumo of the same version are always installed there (sumolib checks `net info`,
# traci and libsumo are what `bench traci` compares against).
#
# `setup.sh --no-python` skips building the Python package (scripts/tat-sumo, which
# only needs SUMO, passes it: a change under src/ would otherwise rebuild the package
# in release before every run).
#
# PyTorch is deliberately not installed (no test needs it; the wheel is several GB):
# `tat-sumo bench model` compares against it when it is there, after
#   .venv/bin/python -m pip install torch
# and skips its rows with a note otherwise.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
venv="$root/.venv"
SUMO_PYPI_VERSION=1.28.0

version_ok() { # $1 = path of a sumo binary
  # The whole output first, then bash's own matching: a pipe into `head` could kill
  # sumo with SIGPIPE, which pipefail turns into "not found" (seen under load).
  local out
  out=$("$1" --version 2>/dev/null) || return 1
  [[ ${out%%$'\n'*} =~ ([0-9]+)[._]([0-9]+)[._][0-9]+ ]] || return 1
  local a=${BASH_REMATCH[1]} b=${BASH_REMATCH[2]}
  (( a > 1 || (a == 1 && b >= 28) ))
}

found=""
if [[ -n ${SUMO_HOME:-} && -x $SUMO_HOME/bin/sumo ]] && version_ok "$SUMO_HOME/bin/sumo"; then
  found="$SUMO_HOME/bin/sumo"
elif command -v sumo >/dev/null 2>&1 && version_ok "$(command -v sumo)"; then
  found=$(command -v sumo)
else
  for s in "$venv"/lib/python3*/site-packages/sumo/bin/sumo; do
    if [[ -x $s ]] && version_ok "$s"; then found=$s; fi
  done
fi

if [[ ! -x $venv/bin/python ]]; then
  python3 -m venv "$venv"
fi
pkgs=("traci==$SUMO_PYPI_VERSION" "sumolib==$SUMO_PYPI_VERSION" "libsumo==$SUMO_PYPI_VERSION")
[[ -z $found ]] && pkgs+=("eclipse-sumo==$SUMO_PYPI_VERSION")
# The Python package's own needs (tat_sumo, below): numpy and gymnasium to run it,
# pytest and safetensors for its tests, maturin to build it.
pkgs+=(numpy "gymnasium>=1.0" pytest safetensors "maturin>=1.9,<2")
# Which are missing, asked of the venv once (a pip call per package is slow).
mapfile -t missing < <("$venv/bin/python" - "${pkgs[@]}" <<'PY'
import re, sys
from importlib.metadata import PackageNotFoundError, version
for spec in sys.argv[1:]:
    try:
        version(re.split("[=<>]", spec)[0])
    except PackageNotFoundError:
        print(spec)
PY
)
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]} into $venv" >&2
  "$venv/bin/python" -m pip install --disable-pip-version-check -q "${missing[@]}"
fi
if [[ -z $found ]]; then
  for s in "$venv"/lib/python3*/site-packages/sumo/bin/sumo; do
    if [[ -x $s ]] && version_ok "$s"; then found=$s; fi
  done
fi
if [[ -z $found ]]; then
  echo "setup: no SUMO >= 1.28 after installing eclipse-sumo==$SUMO_PYPI_VERSION into $venv;" \
       "install SUMO 1.28 and set SUMO_HOME" >&2
  exit 1
fi
version=$("$found" --version 2>/dev/null || true)
echo "setup: using $found (${version%%$'\n'*})" >&2

# The Python package tat_sumo (python/: PyO3 + maturin, a workspace member), built from
# this checkout in release mode into .venv when it is missing or older than the
# sources it is built from (a digest of them is kept beside it). It uses
# $CARGO_TARGET_DIR like cargo (default target/), so it shares target/release with
# `cargo build --release`.
if [[ ${1:-} == --no-python ]]; then
  exit 0
fi
stamp="$venv/.tat_sumo.sources"
digest=$(cd "$root" && { ls Cargo.toml Cargo.lock python/Cargo.toml python/pyproject.toml;
  find src python/src python/tat_sumo -type f \( -name '*.rs' -o -name '*.py' \); } \
  | LC_ALL=C sort | xargs sha256sum | sha256sum | cut -d' ' -f1)
if [[ ! -f $stamp || $(<"$stamp") != "$digest" ]] \
   || ! "$venv/bin/python" -c "import tat_sumo._native" >/dev/null 2>&1; then
  echo "setup: building the Python package tat_sumo into $venv (release build; minutes the first time)" >&2
  PATH="$venv/bin:$PATH" "$venv/bin/python" -m pip install --disable-pip-version-check -q \
    --no-build-isolation --no-deps --force-reinstall "$root/python"
  echo "$digest" >"$stamp"
fi
