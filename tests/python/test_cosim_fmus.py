"""`curvebridge cosim` on curvebridge's own bridge.fmu and train.fmu through the
system.ssp that `curvebridge fmu` writes, against the in-process `curvebridge simulate`.

Reference: `simulate --bridge B10 --speed 60 --irregularity-class 0` (dt = 1 ms). Tolerance
on every peak displacement response (span midspan lateral / vertical, pier top lateral;
the FMUs' running `_peak` outputs): 0.5 % with the iterative algorithm, 2 % with Jacobi at
h = 1 ms. (simulate's accelerations are low-pass filtered after the run, the FMUs' running
peaks are not, so accelerations are compared in test_fmu_bridge_train.py on histories.)
The SSP file is also checked against the SSP 1.0 XML schema by FMPy's reader.
"""

import csv
import json
import subprocess

import pytest

from test_cosim import BIN, ROOT, cosim


@pytest.fixture(scope="module")
def shipped(tmp_path_factory):
    out = tmp_path_factory.mktemp("shipped")
    subprocess.run([BIN, "fmu", "--bridge", "B10", "--out", str(out)], check=True, capture_output=True)
    return out


def test_system_ssp_is_valid_ssp_and_connects_every_coupling_variable(shipped):
    from fmpy import read_model_description
    from fmpy.ssp.ssd import read_ssd

    ssd = read_ssd(str(shipped / "system.ssp"), validate=True)
    assert sorted(c.name for c in ssd.system.elements) == ["bridge", "train"]
    md = {n: read_model_description(str(shipped / f"{n}.fmu")) for n in ("bridge", "train")}
    outs = {n: {v.name for v in m.modelVariables if v.causality == "output"} for n, m in md.items()}
    ins = {n: {v.name for v in m.modelVariables if v.causality == "input"} for n, m in md.items()}
    expected = len(outs["train"] & ins["bridge"]) + len(outs["bridge"] & ins["train"])
    assert expected > 0 and len(ssd.system.connections) == expected


def run_case(shipped, algorithm, steps):
    row = next(r for r in csv.DictReader(open(ROOT / "examples" / "s-curve" / "inventory.csv"))
               if r["id"] == "B10")
    start = float(row["start_chainage_m"])
    end = start + int(row["n_spans"]) * float(row["span_m"])
    s0 = start - 40.0  # simulate's approach length
    # simulate's dynamic window: each vehicle integrated from 100 m before the bridge
    # until its last axle has left it.
    sets = ["bridge.speed_kmh=60", "train.speed_kmh=60", "bridge.irregularity_class=0",
            f"bridge.irregularity_fade_start_m={s0}", "bridge.irregularity_fade_m=20",
            f"train.start_chainage_m={s0}", f"train.dynamic_from_m={start - 100.0}",
            f"train.dynamic_to_m={end}"]
    stop = steps * 1e-3
    args = ["--step", "0.001", "--stop", repr(stop), "--algorithm", algorithm, "--tolerance", "1e-4",
            "--json", "--output-interval", repr(stop), "--outputs", "bridge.*_peak"]
    for s in sets:
        args += ["--set", s]
    report = json.loads(cosim(shipped / "system.ssp", *args).stdout)
    assert report["unconverged_steps"] == 0
    return {e["name"]: e["last"] for e in report["extremes"]}


def simulate_peaks(report):
    """The peak displacements (m) of `simulate --json` under the names of the bridge FMU's
    running-peak outputs: midspan lateral and vertical of every span, pier top lateral."""
    want = {}
    for s in report["spans"]:
        i = s["index"]
        want[f"bridge.span[{i}].midspan_lateral_disp_peak"] = 1e-3 * max(
            abs(s["midspan_lateral_disp_max_mm"]), abs(s["midspan_lateral_disp_min_mm"]))
        want[f"bridge.span[{i}].midspan_vertical_disp_peak"] = 1e-3 * s["midspan_vertical_disp_max_abs_mm"]
    for p in report["piers"]:
        i = p["index"]
        want[f"bridge.pier[{i}].top_lateral_disp_peak"] = 1e-3 * max(
            abs(p["top_lateral_disp_max_mm"]), abs(p["top_lateral_disp_min_mm"]))
    return want


@pytest.fixture(scope="module")
def reference():
    r = subprocess.run([BIN, "simulate", "--bridge", "B10", "--speed", "60", "--irregularity-class", "0",
                        "--dt", "0.001", "--json"], capture_output=True, text=True, check=True)
    return json.loads(r.stdout)


@pytest.mark.parametrize("algorithm, tol", [("iterative", 0.005), ("jacobi", 0.02)])
def test_cosim_reproduces_simulate_peaks(shipped, reference, algorithm, tol):
    got = run_case(shipped, algorithm, reference["steps"])
    want = simulate_peaks(reference)
    assert len(want) >= 3
    for k, v in want.items():
        assert v > 0 and abs(got[k] - v) <= tol * v, f"{algorithm} {k}: cosim {got[k]} vs simulate {v}"


def test_shipped_ssp_alone_reproduces_simulate_on_a_curved_bridge_with_irregularity(tmp_path):
    """`curvebridge fmu --bridge B40` writes a system.ssp whose parameter values and stop
    time are those of `simulate --bridge B40 --speed 80 --irregularity-class 5 --seed 1`
    (the shipped case's speed and irregularity; approach, fade-in, the train's
    dynamic window, run length); `cosim` on it as shipped must reproduce that `simulate`
    (same FRA sample over the whole route) on every peak displacement within 0.5 %
    (iterative, tolerance 1e-4). B40 lies on the R = 500 m arc, so the lateral responses
    are of physical size."""
    subprocess.run([BIN, "fmu", "--bridge", "B40", "--out", str(tmp_path)], check=True,
                   capture_output=True)
    ref = json.loads(subprocess.run(
        [BIN, "simulate", "--bridge", "B40", "--speed", "80", "--irregularity-class", "5",
         "--seed", "1", "--json"], capture_output=True, text=True, check=True).stdout)
    stop = ref["steps"] * 1e-3
    report = json.loads(cosim(tmp_path / "system.ssp", "--algorithm", "iterative",
                              "--tolerance", "1e-4", "--json", "--output-interval", repr(stop),
                              "--outputs", "bridge.*_peak").stdout)
    assert report["steps"] == ref["steps"]  # the SSP's stop time is simulate's run length
    got = {e["name"]: e["last"] for e in report["extremes"]}
    for s in ref["spans"]:
        i = s["index"]
        lat = 1e-3 * max(abs(s["midspan_lateral_disp_max_mm"]), abs(s["midspan_lateral_disp_min_mm"]))
        ver = 1e-3 * s["midspan_vertical_disp_max_abs_mm"]
        assert lat > 1e-4
        for name, want in [(f"bridge.span[{i}].midspan_lateral_disp_peak", lat),
                           (f"bridge.span[{i}].midspan_vertical_disp_peak", ver)]:
            assert abs(got[name] - want) <= 0.005 * want, f"{name}: cosim {got[name]} vs simulate {want}"
