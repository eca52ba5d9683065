#!/usr/bin/env bash
# Run every test of curvebridge. Installs what the tests need itself: a Python venv in
# .venv with fmpy, numpy, scikit-learn, pythonfmu, libcosimpy and pytest
# (tests/python/requirements.txt).
# Heavy validation runs in release mode.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)

if [ ! -x .venv/bin/python ]; then
  python3 -m venv .venv
fi
.venv/bin/python -m pip install --quiet --disable-pip-version-check -r tests/python/requirements.txt
export CURVEBRIDGE_PYTHON="$root/.venv/bin/python"

# The release profile's fat LTO and single code generation unit (Cargo.toml) make the
# same bits more slowly to build: every test binary would take a long link (about 10 more
# minutes on 2 cores), so the tests build without them.
export CARGO_PROFILE_RELEASE_LTO=false CARGO_PROFILE_RELEASE_CODEGEN_UNITS=16

echo "== cargo build --release"
cargo build --release --workspace
export CURVEBRIDGE_BIN="$root/target/release/curvebridge"

echo "== cargo test --release"
cargo test --release --workspace

echo "== python tests (fmpy, scikit-learn)"
set +e
.venv/bin/python -m pytest -q tests/python
status=$?
set -e
# pytest exits 5 when it collected no test: not a failure of ours.
if [ "$status" -ne 0 ] && [ "$status" -ne 5 ]; then
  exit "$status"
fi
echo "all tests passed"
