#!/usr/bin/env bash
# Run every test of curvebridge. Installs what the tests need itself: a Python venv in
# .venv with fmpy, numpy, scikit-learn, pythonfmu, libcosimpy and pytest
# (tests/python/requirements.txt); on x86-64 Linux the Windows toolchain of the FMUs'
# win64 binaries (the Rust target x86_64-pc-windows-gnu, Debian's MinGW-w64 linker) and
# wine64, which runs them in tests/python/test_windows_wine.py.
# Heavy validation runs in release mode.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)

if [ ! -x .venv/bin/python ]; then
  python3 -m venv .venv
fi
.venv/bin/python -m pip install --quiet --disable-pip-version-check -r tests/python/requirements.txt
export CURVEBRIDGE_PYTHON="$root/.venv/bin/python"

windows=0
if [ "$(uname -s)-$(uname -m)" = "Linux-x86_64" ]; then
  windows=1
  need=()
  command -v x86_64-w64-mingw32-gcc >/dev/null || need+=(gcc-mingw-w64-x86-64)
  [ -x /usr/lib/wine/wine64 ] || command -v wine64 >/dev/null || need+=(wine64)
  if [ ${#need[@]} -gt 0 ]; then
    echo "== apt-get install ${need[*]}"
    if [ "$(id -u)" -eq 0 ]; then
      apt-get update -qq
      DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${need[@]}" >/dev/null
    else
      sudo apt-get update -qq
      sudo DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${need[@]}" >/dev/null
    fi
  fi
  if command -v rustup >/dev/null && ! rustup target list --installed | grep -qx x86_64-pc-windows-gnu; then
    echo "== rustup target add x86_64-pc-windows-gnu"
    rustup target add x86_64-pc-windows-gnu || echo "warning: the Rust target x86_64-pc-windows-gnu could not be added"
  fi
  # Without the Rust target the builds below are left to the wine test, which then fails
  # with cargo's message.
  if command -v rustup >/dev/null && ! rustup target list --installed | grep -qx x86_64-pc-windows-gnu; then
    windows=0
  fi
fi

# The release profile's fat LTO and single code generation unit (Cargo.toml) make the
# same bits more slowly to build: every test binary would take a long link (about 10 more
# minutes on 2 cores), so the tests build without them.
export CARGO_PROFILE_RELEASE_LTO=false CARGO_PROFILE_RELEASE_CODEGEN_UNITS=16

echo "== cargo build --release"
cargo build --release --workspace
export CURVEBRIDGE_BIN="$root/target/release/curvebridge"
if [ "$windows" -eq 1 ]; then
  # The FMUs' win64 binaries (both FMI versions) and the master example the wine test
  # runs, for Windows and for Linux; built after the Linux binaries, so `curvebridge fmu`
  # finds them up to date.
  echo "== cargo build --release --target x86_64-pc-windows-gnu"
  cargo build --release --target x86_64-pc-windows-gnu -p curvebridge-fmu-bridge \
    -p curvebridge-fmu-train -p curvebridge-fmu-bridge3 -p curvebridge-fmu-train3
  cargo build --release --target x86_64-pc-windows-gnu -p curvebridge-master --example cosim_peaks
  cargo build --release -p curvebridge-master --example cosim_peaks
fi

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
