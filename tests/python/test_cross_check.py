"""`curvebridge fmu --cross-check DIR`: the FMI Cross-Check test cases of both FMUs
(modelica/fmi-cross-check layout `fmus/<2.0|3.0>/cs/<platform>/curvebridge/<version>/<model>/`
with the .fmu, `_in.csv`, `_ref.csv`, `_ref.opt`). fmpy's cross-check validator passes on
the tree, and fmpy re-simulates each FMU alone from its `_in.csv` (as an importing tool of
the cross-check does) to the `_ref.csv` values.
"""

import os
import subprocess
from pathlib import Path

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.cross_check import validate_result
from fmpy.cross_check.validate_vendor_repo import read_csv, validate_repo, validate_test_fmu
from fmpy.util import read_ref_opt_file

BIN = os.environ.get("CURVEBRIDGE_BIN", str(Path(__file__).resolve().parents[2] / "target/release/curvebridge"))


@pytest.fixture(scope="module")
def tree(tmp_path_factory):
    root = tmp_path_factory.mktemp("xc")
    for version in ("2", "3"):
        out = tmp_path_factory.mktemp(f"fmu{version}")
        r = subprocess.run([BIN, "fmu", "--fmi-version", version, "--out", str(out),
                            "--cross-check", str(root)], capture_output=True, text=True)
        assert r.returncode == 0, r.stderr
    return root


def case_dirs(root, fmi_version):
    base = root / "fmus" / fmi_version / "cs"
    return sorted(p for p in base.glob("*/curvebridge/*/*") if p.is_dir())


def test_fmpy_cross_check_validator_passes_on_the_tree(tree):
    fmu_count, result_count, problems = validate_repo(str(tree))
    print(f"\nfmpy validate_repo: {fmu_count} FMUs, {result_count} results, {len(problems)} problems")
    assert problems == []
    platforms = {p.parts[-4] for p in case_dirs(tree, "2.0")}
    assert "linux64" in platforms
    # fmpy's repository walk counts every case folder but checks FMI 1.0 and 2.0 only;
    # its per-FMU check takes the FMI 3.0 ones.
    dirs3 = case_dirs(tree, "3.0")
    assert fmu_count == 2 * len(platforms) + len(dirs3)
    assert {p.parts[-4] for p in dirs3} >= {"x86_64-linux"} and len(dirs3) == 2 * len(platforms)
    for d in dirs3:
        assert validate_test_fmu(str(d)) == [], d
    for d in case_dirs(tree, "2.0") + dirs3:
        for f in d.iterdir():
            assert f.stat().st_size <= (10e6 if f.suffix == ".fmu" else 1e6), f
        names = read_csv(str(d / f"{d.name}_ref.csv")).dtype.names
        assert 1 < len(names) <= 11, names  # time and at most 10 variables


@pytest.mark.parametrize("fmi_version", ["2.0", "3.0"])
@pytest.mark.parametrize("model", ["bridge", "train"])
def test_fmpy_resimulates_each_fmu_alone_to_its_reference(tree, fmi_version, model):
    platform = "linux64" if fmi_version == "2.0" else "x86_64-linux"
    (d,) = [p for p in case_dirs(tree, fmi_version) if p.parts[-4] == platform and p.name == model]
    opts = read_ref_opt_file(str(d / f"{model}_ref.opt"))
    inputs = read_csv(str(d / f"{model}_in.csv"))
    ref = read_csv(str(d / f"{model}_ref.csv"))
    names = list(ref.dtype.names[1:])
    res = simulate_fmu(str(d / f"{model}.fmu"), start_time=opts["StartTime"], stop_time=opts["StopTime"],
                       output_interval=opts["StepSize"], input=inputs, output=names)
    assert validate_result(result=res, reference=ref, t_start=opts["StartTime"], t_stop=opts["StopTime"]) is None
    # At every reference time, every reference variable: the same numbers (the same binary
    # with the same inputs; the CSV keeps the shortest round-trip decimal of each value).
    idx = np.searchsorted(res["time"], ref["time"] - 1e-9)
    assert np.allclose(res["time"][idx], ref["time"], rtol=0, atol=1e-9)
    worst = 0.0
    for n in names:
        scale = max(np.max(np.abs(ref[n])), 1e-300)
        diff = np.max(np.abs(res[n][idx] - ref[n])) / scale
        worst = max(worst, diff)
        assert diff <= 1e-12, f"{model} {fmi_version} {n}: fmpy differs from _ref.csv by {diff:.3e} of its peak"
    varying = [n for n in names if np.ptp(ref[n]) > 0]
    assert varying, f"{model}: no reference variable moves"
    print(f"\n{model} FMI {fmi_version}: {len(inputs.dtype.names) - 1} inputs x {len(inputs)} rows, "
          f"{len(names)} reference variables ({len(varying)} varying), worst difference {worst:.1e}")
