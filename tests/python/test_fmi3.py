"""The FMI 3.0 co-simulation versions of bridge.fmu and train.fmu
(`curvebridge fmu --fmi-version 3`), built from the same model libraries as the FMI 2.0
ones, and the master's FMI 3.0 import.

References and tolerances:
- fmpy's `validate_fmu` (FMI 3.0 schema, variable names, ModelStructure, units, one
  independent variable, unique value references): no problem reported.
- fmpy's `simulate_fmu` runs each FMI 3.0 FMU alone; its outputs equal those of the
  FMI 2.0 twin run the same way (1e-12 relative: same model code, same inputs).
- `curvebridge cosim` of the FMI 3.0 pair against the FMI 2.0 pair (the shipped
  system.ssp of each, Jacobi and iterative): every recorded output within 1e-9 relative
  (issue 14 acceptance).
- Mixed systems (FMI 2.0 bridge with FMI 3.0 train, and the reverse): every peak within
  1e-9 relative of the FMI 2.0 pair.
"""

import json
import shutil
import subprocess
import zipfile
from pathlib import Path

import numpy as np
import pytest

from test_cosim import BIN, cosim, read_csv


def build(out: Path, *flags: str) -> Path:
    r = subprocess.run([BIN, "fmu", "--out", str(out), *flags], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return out


@pytest.fixture(scope="module")
def fmi2(tmp_path_factory):
    return build(tmp_path_factory.mktemp("fmi2"))


@pytest.fixture(scope="module")
def fmi3(tmp_path_factory):
    return build(tmp_path_factory.mktemp("fmi3"), "--fmi-version", "3")


def test_fmpy_validates_both_fmi3_fmus(fmi3):
    from fmpy import read_model_description
    from fmpy.validation import validate_fmu

    for name in ("bridge", "train"):
        fmu = fmi3 / f"{name}.fmu"
        assert validate_fmu(str(fmu)) == [], name
        md = read_model_description(str(fmu))
        assert md.fmiVersion == "3.0" and md.coSimulation is not None
        # fmpy keeps the FMI 2.0 attribute names, filled from the FMI 3.0 ones.
        assert md.coSimulation.canGetAndSetFMUstate and md.coSimulation.canSerializeFMUstate
        with zipfile.ZipFile(fmu) as z:
            assert f"binaries/x86_64-linux/{name}.so" in z.namelist()
            assert "model.png" in z.namelist()


def test_fmi3_fmus_carry_windows_binaries():
    import os
    import platform
    import tempfile

    if platform.system() != "Linux" or platform.machine() != "x86_64":
        pytest.skip("the Windows binaries are cross-built on x86-64 Linux")
    with tempfile.TemporaryDirectory() as d:
        r = subprocess.run([BIN, "fmu", "--fmi-version", "3", "--platforms", "x86_64-linux,x86_64-windows",
                            "--out", d], capture_output=True, text=True)
        assert r.returncode == 0, r.stderr
        for name in ("bridge", "train"):
            with zipfile.ZipFile(os.path.join(d, f"{name}.fmu")) as z:
                dll = z.read(f"binaries/x86_64-windows/{name}.dll")
                assert dll[:2] == b"MZ", name


def test_fmi3_and_fmi2_model_descriptions_agree_on_every_float64(fmi2, fmi3):
    """Same names, causalities, units and (for Float64/Real) value references."""
    from fmpy import read_model_description

    for name in ("bridge", "train"):
        v2 = {v.name: v for v in read_model_description(str(fmi2 / f"{name}.fmu")).modelVariables}
        v3 = {v.name: v for v in read_model_description(str(fmi3 / f"{name}.fmu")).modelVariables}
        assert set(v3) - set(v2) == {"time"}, name
        assert v3["time"].causality == "independent"
        for n, a in v2.items():
            b = v3[n]
            assert (a.causality, a.unit) == (b.causality, b.unit), n
            if a.type == "Real":
                assert b.type == "Float64" and a.valueReference == b.valueReference, n
        refs = [v.valueReference for v in v3.values()]
        assert len(refs) == len(set(refs)), "FMI 3.0 references are unique over all types"


def simulate_alone(fmu: Path, outputs):
    from fmpy import simulate_fmu

    return simulate_fmu(str(fmu), stop_time=0.05, step_size=1e-3, output_interval=1e-3,
                        start_values={"speed_kmh": 60.0}, output=outputs)


@pytest.mark.parametrize("name", ["bridge", "train"])
def test_fmpy_simulates_each_fmi3_fmu_as_its_fmi2_twin(fmi2, fmi3, name):
    from fmpy import read_model_description

    md = read_model_description(str(fmi3 / f"{name}.fmu"))
    outputs = [v.name for v in md.modelVariables if v.causality == "output"][:40]
    r3 = simulate_alone(fmi3 / f"{name}.fmu", outputs)
    r2 = simulate_alone(fmi2 / f"{name}.fmu", outputs)
    assert len(r3) == len(r2) == 51
    for o in outputs:
        a, b = r2[o], r3[o]
        assert np.all(np.isfinite(b)), o
        assert np.allclose(a, b, rtol=1e-12, atol=1e-300), o


def run(system, algorithm, stop, out):
    # FMI 3.0 co-simulation has no input derivatives: both pairs are coupled with held
    # inputs (--extrapolation 0), the one coupling the two versions share.
    r = cosim(system, "--step", "0.001", "--stop", repr(stop), "--algorithm", algorithm,
              "--tolerance", "1e-4", "--extrapolation", "0", "--out", str(out), "--json")
    return json.loads(r.stdout), read_csv(out)


def assert_same(a, b, rtol=1e-9):
    assert set(a) == set(b)
    for k in a:
        scale = max(np.max(np.abs(a[k])), 1e-300)
        err = np.max(np.abs(a[k] - b[k])) / scale
        assert err <= rtol, (k, err)


@pytest.mark.parametrize("algorithm,stop", [("jacobi", 2.0), ("iterative", 0.3)])
def test_fmi3_pair_equals_fmi2_pair_in_our_master(fmi2, fmi3, tmp_path, algorithm, stop):
    """Every recorded output of the shipped system, 1e-9 relative to its largest value."""
    rep2, h2 = run(fmi2 / "system.ssp", algorithm, stop, tmp_path / "fmi2.csv")
    rep3, h3 = run(fmi3 / "system.ssp", algorithm, stop, tmp_path / "fmi3.csv")
    assert rep2["steps"] == rep3["steps"] > 0
    assert_same(h2, h3)
    peak = {e["name"]: e for e in rep3["extremes"]}
    assert any(abs(e["max"]) > 0 for e in peak.values())


def mixed_system(tmp: Path, base: Path, bridge_from: Path, train_from: Path) -> Path:
    """The shipped system.ssp of `base`, with its FMUs replaced by those given."""
    d = tmp / "mixed"
    with zipfile.ZipFile(base / "system.ssp") as z:
        z.extractall(d)
    shutil.copy(bridge_from / "bridge.fmu", d / "resources" / "bridge.fmu")
    shutil.copy(train_from / "train.fmu", d / "resources" / "train.fmu")
    return d


@pytest.mark.parametrize("order", ["fmi2-bridge+fmi3-train", "fmi3-bridge+fmi2-train"])
def test_a_mixed_fmi2_fmi3_system_gives_the_same_peaks(fmi2, fmi3, tmp_path, order):
    bridge_from, train_from = (fmi2, fmi3) if order.startswith("fmi2") else (fmi3, fmi2)
    system = mixed_system(tmp_path, fmi2, bridge_from, train_from)
    rep2, _ = run(fmi2 / "system.ssp", "jacobi", 2.0, tmp_path / "fmi2.csv")
    rep, _ = run(system, "jacobi", 2.0, tmp_path / "mixed.csv")
    p2 = {e["name"]: e for e in rep2["extremes"]}
    pm = {e["name"]: e for e in rep["extremes"]}
    assert set(p2) == set(pm)
    for k, e in p2.items():
        for f in ("min", "max"):
            scale = max(abs(e[f]), 1e-300)
            assert abs(pm[k][f] - e[f]) <= 1e-9 * scale, (k, f, e[f], pm[k][f])
