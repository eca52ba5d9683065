"""Shared helpers of the FMU tests (no tests here): locate the release build, build what is missing."""

import os

import numpy as np
import subprocess
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def release_dir() -> Path:
    """target/release of this checkout (or the one CURVEBRIDGE_BIN lives in)."""
    binary = os.environ.get("CURVEBRIDGE_BIN")
    if binary:
        return Path(binary).resolve().parent
    return ROOT / "target" / "release"


def cargo_build(*args: str) -> None:
    subprocess.run(["cargo", "build", "--release", *args], cwd=ROOT, check=True)


def curvebridge_bin() -> Path:
    path = Path(os.environ.get("CURVEBRIDGE_BIN", release_dir() / "curvebridge"))
    if not path.exists():
        cargo_build("-p", "curvebridge")
    return path


def pack_test_fmus(out_dir: Path) -> dict:
    """Package the generic layer's test FMUs (beam, oscillator) into out_dir."""
    tool = release_dir() / "examples" / "pack_test_fmus"
    libs = [release_dir() / "examples" / f"lib{n}_fmu.so" for n in ("beam", "oscillator")]
    if not tool.exists() or not all(p.exists() for p in libs):
        cargo_build("-p", "curvebridge-fmi2", "--examples")
    subprocess.run([str(tool), str(out_dir)], check=True, capture_output=True)
    return {n: out_dir / f"{n}.fmu" for n in ("beam", "oscillator")}


def exported_symbols(so_path: Path) -> list:
    out = subprocess.run(["nm", "-D", "--defined-only", str(so_path)], check=True,
                         capture_output=True, text=True).stdout
    return sorted(line.split()[-1] for line in out.splitlines() if line.strip())


def linked_libraries(so_path: Path) -> list:
    out = subprocess.run(["ldd", str(so_path)], check=True, capture_output=True, text=True).stdout
    return [line.split()[0] for line in out.splitlines() if line.strip()]


ALLOWED_LIBS = ("linux-vdso.so", "libc.so", "libm.so", "libgcc_s.so", "ld-linux", "/lib64/ld-linux")

FMI2_CS_FUNCTIONS = sorted("""
fmi2GetTypesPlatform fmi2GetVersion fmi2SetDebugLogging fmi2Instantiate fmi2FreeInstance
fmi2SetupExperiment fmi2EnterInitializationMode fmi2ExitInitializationMode fmi2Terminate
fmi2Reset fmi2GetReal fmi2GetInteger fmi2GetBoolean fmi2GetString fmi2SetReal fmi2SetInteger
fmi2SetBoolean fmi2SetString fmi2GetFMUstate fmi2SetFMUstate fmi2FreeFMUstate
fmi2SerializedFMUstateSize fmi2SerializeFMUstate fmi2DeSerializeFMUstate
fmi2GetDirectionalDerivative fmi2SetRealInputDerivatives fmi2GetRealOutputDerivatives
fmi2DoStep fmi2CancelStep fmi2GetStatus fmi2GetRealStatus fmi2GetIntegerStatus
fmi2GetBooleanStatus fmi2GetStringStatus
""".split())


def fryba_midspan(t, v, L, EI, mu, P, modes=31):
    """Frýba's undamped series (docs/references.md §6.1), midspan, 0 ≤ t ≤ L/v, odd modes."""
    w1 = np.pi ** 2 * np.sqrt(EI / mu) / L ** 2
    om = np.pi * v / L
    alpha = om / w1
    w0 = 2 * P * L ** 3 / (np.pi ** 4 * EI)
    w = np.zeros_like(t)
    for j in range(1, 2 * modes, 2):
        w += (w0 / (j ** 2 * (j ** 2 - alpha ** 2)) * (np.sin(j * om * t) - alpha / j * np.sin(j ** 2 * w1 * t))
              * np.sin(j * np.pi / 2))
    return w
