"""The shipped system (`curvebridge fmu` → system.ssp, OspSystemStructure.xml) is the seed's
case: bridge R400 (3 × 32 m on 20 m piers, on the R = 400 m arc of the S-curve) at
80 km/h (unbalanced lateral acceleration 0.55 m/s²) over FRA class 5 irregularity, seed 1.

1. `curvebridge cosim system.ssp --algorithm jacobi` against `curvebridge simulate` of the
   same case: every midspan lateral / vertical and pier-top lateral peak displacement
   nonzero and within 2 % (the tolerance docs/cosim.md states for Jacobi at h = 1 ms).
2. DNV/OSP libcosim (libcosimpy 0.0.6) runs system.ssp and OspSystemStructure.xml to the
   stop time; every span and pier peak within 1 % of `curvebridge cosim --algorithm jacobi`
   of the same file (libcosim's fixed-step algorithm is a Jacobi scheme).
"""

import csv
import importlib.util
import json
import subprocess
import zipfile

import pytest

from test_cosim import BIN, ROOT, cosim
from test_cosim_fmus import simulate_peaks

STEP = 1e-3


@pytest.fixture(scope="module")
def shipped(tmp_path_factory):
    out = tmp_path_factory.mktemp("shipped seed case")
    subprocess.run([BIN, "fmu", "--out", str(out)], check=True, capture_output=True)
    return out


def seed_bridge(shipped):
    with zipfile.ZipFile(shipped / "bridge.fmu") as z:
        interface = json.loads(z.read("resources/interface.json"))
        bridges = json.loads(z.read("resources/bridges.json"))
    return next(b for b in bridges if b["id"] == interface["bridge_id"])


def stop_time(shipped):
    spec = importlib.util.spec_from_file_location("fmpy_cosim", ROOT / "examples" / "fmpy_cosim.py")
    example = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(example)
    return example.ssp_case(str(shipped / "system.ssp"))[1]


@pytest.fixture(scope="module")
def jacobi(shipped):
    stop = stop_time(shipped)
    report = json.loads(cosim(shipped / "system.ssp", "--algorithm", "jacobi", "--json",
                              "--output-interval", repr(stop), "--outputs", "bridge.*_peak").stdout)
    return {e["name"]: e["last"] for e in report["extremes"]}, report


def test_shipped_system_is_the_seed_case_on_the_arc(shipped):
    b = seed_bridge(shipped)
    assert b["id"] == "R400"
    # The R = 400 m arc runs from chainage 2550 m to 3650 m (examples/s-curve/route.toml).
    assert 2550.0 < b["start_chainage_m"] - 100.0
    assert b["start_chainage_m"] + b["n_spans"] * b["span_m"] < 3650.0


def test_shipped_system_reproduces_simulate_of_the_same_case(shipped, jacobi, tmp_path):
    b = seed_bridge(shipped)
    inv = tmp_path / "inventory.csv"
    with open(inv, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["id", "start_chainage_m", "n_spans", "span_m", "pier_heights_m", "pier_type",
                    "girder_b2_m", "pier_b2_m", "delta_h_m", "radius_m", "hand", "cant_mm",
                    "alignment"])
        w.writerow([b["id"], b["start_chainage_m"], b["n_spans"], b["span_m"],
                    ";".join(str(h) for h in b["pier_heights_m"]), "round_ended_solid",
                    b["girder_b2_m"], b["pier_b2_m"], b["delta_h_m"], 400.0, "left", 105.0, "arc"])
    ref = json.loads(subprocess.run(
        [BIN, "simulate", "--inventory", str(inv), "--bridge", b["id"], "--speed", "80",
         "--irregularity-class", "5", "--seed", "1", "--dt", repr(STEP), "--json"],
        capture_output=True, text=True, check=True).stdout)
    got, report = jacobi
    assert report["steps"] == ref["steps"]  # the SSP's stop time is simulate's run length
    want = simulate_peaks(ref)
    assert len(want) == 3 * b["n_spans"] - 1
    for k, v in want.items():
        assert v > 1e-5, f"{k}: simulate peak {v} m is not a physical response"
        assert abs(got[k] - v) <= 0.02 * v, f"{k}: cosim jacobi {got[k]} vs simulate {v}"


def libcosim_peaks(execution, stop):
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimObserver import CosimObserver

    observer = CosimObserver.create_last_value()
    assert execution.add_observer(observer)
    bridge = execution.slave_index_from_instance_name("bridge")
    peaks = [v for v in execution.slave_variables(bridge)
             if v.name.decode().endswith("_peak") and v.type == CosimVariableType.REAL.value]
    assert peaks
    assert execution.simulate_until(round(stop * 1e9)), "libcosim stopped before the stop time"
    values = observer.last_real_values(bridge, [v.reference for v in peaks])
    return {f"bridge.{v.name.decode()}": x for v, x in zip(peaks, values)}


@pytest.mark.parametrize("route", ["system.ssp", "OspSystemStructure.xml"])
def test_libcosim_runs_the_shipped_system_and_agrees_with_cosim_jacobi(shipped, jacobi, route):
    from libcosimpy.CosimExecution import CosimExecution

    stop = stop_time(shipped)
    path = str(shipped / route)
    if route.endswith(".ssp"):
        execution = CosimExecution.from_ssp_file(path, step_size=round(STEP * 1e9))
    else:
        execution = CosimExecution.from_osp_config_file(path)
    got = libcosim_peaks(execution, stop)
    want, _ = jacobi
    n = seed_bridge(shipped)["n_spans"]
    names = [f"bridge.span[{i}].midspan_{d}_disp_peak" for i in range(n) for d in ("lateral", "vertical")]
    names += [f"bridge.pier[{i}].top_lateral_disp_peak" for i in range(n - 1)]
    for name in names:
        v = want[name]
        assert v > 1e-5 and abs(got[name] - v) <= 0.01 * v, f"{route} {name}: libcosim {got[name]} vs cosim {v}"
