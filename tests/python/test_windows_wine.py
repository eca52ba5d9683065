"""The Windows binaries of the FMUs under wine: the project's own master, cross-compiled for
Windows (the `cosim_peaks` example of curvebridge-master, x86_64-pc-windows-gnu), runs the
shipped system.ssp from the FMUs' Windows DLLs (FMI 2.0 binaries/win64, FMI 3.0
binaries/x86_64-windows), and every monitored peak of the bridge equals that of the same
master built for Linux on the Linux binaries.

The Windows master unpacks each FMU into wine's temporary directory and hands the FMI 2.0
DLL the resource URI a Windows master passes, `file:///C:/users/.../resources` (FMI 3.0:
the path `C:\\users\\...\\resources\\`): the run shows the FMUs map drive-letter URIs to
Windows paths.

Wine 8.0 (Debian 12) lacks `bcryptprimitives.dll`, from which Rust's standard library on
Windows imports `ProcessPrng`: the test builds a stand-in with MinGW from
tests/wine/bcryptprimitives.c and puts it beside the master's .exe (a shim of this test,
never part of an FMU). scripts/test.sh installs wine64 and MinGW-w64.
"""

import os
import platform
import shutil
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
BIN = os.environ.get("CURVEBRIDGE_BIN", str(ROOT / "target/release/curvebridge"))
TARGET = "x86_64-pc-windows-gnu"
TARGET_DIR = Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))

pytestmark = pytest.mark.skipif(
    platform.system() != "Linux" or platform.machine() != "x86_64",
    reason="the wine test runs on x86-64 Linux only (wine64 runs the x86-64 Windows binaries natively)",
)


def wine64():
    for c in (shutil.which("wine64"), "/usr/lib/wine/wine64", shutil.which("wine")):
        if c and Path(c).is_file():
            return c
    pytest.fail("wine64 is not installed (Debian: apt-get install wine64; scripts/test.sh does it)")


def cargo(*args):
    env = dict(os.environ, CARGO_PROFILE_RELEASE_LTO="false", CARGO_PROFILE_RELEASE_CODEGEN_UNITS="16")
    subprocess.run(["cargo", *args], cwd=ROOT, check=True, env=env)


def peaks(text):
    """{name: (bits, value)} of the master's lines `<name> <hex bits> <value>`."""
    out = {}
    for line in text.splitlines():
        name, bits, value = line.split()
        out[name] = (int(bits, 16), float(value))
    return out


@pytest.fixture(scope="module", params=["2", "3"], ids=["fmi2", "fmi3"])
def shipped(request, tmp_path_factory):
    out = tmp_path_factory.mktemp(f"fmu_win{request.param}")
    platforms = "linux64,win64" if request.param == "2" else "x86_64-linux,x86_64-windows"
    r = subprocess.run([BIN, "fmu", "--fmi-version", request.param, "--platforms", platforms,
                        "--out", str(out)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return out


def test_windows_master_runs_the_shipped_system_from_the_windows_binaries(shipped, tmp_path):
    gcc = shutil.which("x86_64-w64-mingw32-gcc")
    assert gcc, "MinGW-w64 is not installed (Debian: apt-get install gcc-mingw-w64-x86-64)"
    wine = wine64()
    # The master, for Linux and for Windows (no-ops when scripts/test.sh built them).
    cargo("build", "--release", "-p", "curvebridge-master", "--example", "cosim_peaks")
    cargo("build", "--release", "--target", TARGET, "-p", "curvebridge-master", "--example", "cosim_peaks")
    exe_built = TARGET_DIR / TARGET / "release/examples/cosim_peaks.exe"
    linux_master = TARGET_DIR / "release/examples/cosim_peaks"
    # The .exe beside the stand-in bcryptprimitives.dll (the application directory is
    # searched first).
    run_dir = tmp_path / "win"
    run_dir.mkdir()
    exe = run_dir / "cosim_peaks.exe"
    shutil.copy(exe_built, exe)
    subprocess.run([gcc, "-shared", "-O2", "-o", str(run_dir / "bcryptprimitives.dll"),
                    str(ROOT / "tests/wine/bcryptprimitives.c"),
                    str(ROOT / "tests/wine/bcryptprimitives.def"), "-ladvapi32"], check=True)
    prefix = TARGET_DIR / "wine-prefix"
    prefix.mkdir(parents=True, exist_ok=True)
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    env.update(WINEPREFIX=str(prefix), WINEDEBUG="-all", WINEARCH="win64",
               WINEDLLOVERRIDES="bcryptprimitives=n;mscoree=;mshtml=;winemenubuilder.exe=")
    ssp = shipped / "system.ssp"
    # Wine sees the Linux file system as drive Z:.
    win = subprocess.run([wine, str(exe), "Z:" + str(ssp).replace("/", "\\")],
                         capture_output=True, text=True, env=env, timeout=900)
    assert win.returncode == 0, f"wine run failed:\n{win.stdout}\n{win.stderr}"
    lin = subprocess.run([str(linux_master), str(ssp)], capture_output=True, text=True, timeout=900)
    assert lin.returncode == 0, lin.stderr
    w, l = peaks(win.stdout), peaks(lin.stdout)
    assert set(w) == set(l) and len(l) > 10, (sorted(w), sorted(l))
    assert any(v > 0.0 for _, v in l.values()), "no response at all"
    worst = 0.0
    differ = []
    for name, (bits, value) in l.items():
        wb, wv = w[name]
        if wb != bits:
            differ.append(name)
        if value != 0.0:
            worst = max(worst, abs(wv - value) / abs(value))
    print(f"\n{shipped.name}: wine vs Linux: {len(l)} monitored peaks, {len(differ)} not bit-identical, "
          f"largest relative difference {worst:.3e}" + (f" ({', '.join(differ)})" if differ else ""))
    print("linux master:", lin.stderr.strip().splitlines()[-1])
    print("wine master:", win.stderr.strip().splitlines()[-1])
    # Bit-identical is expected (the same Rust code; the trigonometry of the irregularity
    # is libm's); a difference of the platforms' math libraries would show as rounding.
    assert worst <= 1e-9, f"peaks differ by up to {worst:.3e}: {differ[:5]}"
