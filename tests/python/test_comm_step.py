"""Any communication step: each FMU integrates at its internal step (`internal_step_s`,
default 1 ms) and takes a longer communication step as several internal steps, the inputs
extrapolated by the derivatives a master sets or held (docs/cosim.md, "Any communication
step"); and `curvebridge cosim`'s output that does not grow with the run.

References and tolerances:
- fmpy's `simulate_fmu` (held inputs) runs each FMU alone, FMI 2.0 and 3.0, at its
  defaults (the DefaultExperiment's 10 s at fmpy's default output interval, which is its
  communication step: 16 ms) and at an output interval of 10 ms, steps the train used to
  refuse; with held inputs a step of k internal steps is k internal steps
  exactly, so every output at the common times equals a run at 1 ms (1e-12 relative): the
  train in its static equilibrium carrying its weight M g (0.5 %), the bridge under a
  static wheel load.
- libcosim (libcosimpy 0.0.6, held inputs) runs the shipped system at a 2 ms and a 10 ms
  step; every peak equals `curvebridge cosim --extrapolation 0` at the same step (1e-9
  relative: the same Jacobi scheme).
- `curvebridge cosim` runs the shipped system at 2, 5 and 10 ms at the default input
  extrapolation of the step; against `simulate` of the same case (1 ms) at 2 ms every
  peak displacement and safety peak within 1 %, beyond every peak displacement within
  10 % (measured: 5.7 % and 6.5 %, docs/cosim.md).
- Default recording: the bridge's monitored responses with their peaks and the train's
  safety peaks, not the coupling signals; `--outputs '*'` records every Real variable.
- Streaming: the peak memory of `cosim` to a 10 s and a 20 s stop time, every step
  recorded to a file, within 10 % (the acceptance's bound).
"""

import csv
import json
import resource
import subprocess
import sys
import zipfile

import numpy as np
import pytest

from test_cosim import BIN, cosim
from test_cosim_fmus import simulate_peaks


@pytest.fixture(scope="module")
def shipped(tmp_path_factory):
    out = tmp_path_factory.mktemp("shipped system")
    subprocess.run([BIN, "fmu", "--out", str(out)], check=True, capture_output=True)
    return out


@pytest.fixture(scope="module")
def shipped3(tmp_path_factory):
    out = tmp_path_factory.mktemp("shipped system fmi3")
    subprocess.run([BIN, "fmu", "--fmi-version", "3", "--out", str(out)], check=True, capture_output=True)
    return out


def r400_reference(shipped):
    """`curvebridge simulate` of the shipped case: the bridge FMU's default bridge (R400, or
    any inventory bridge `fmu --bridge` packed), 80 km/h, FRA class 5, seed 1."""
    with zipfile.ZipFile(shipped / "bridge.fmu") as z:
        interface = json.loads(z.read("resources/interface.json"))
    r = subprocess.run([BIN, "simulate", "--bridge", interface["bridge_id"], "--speed", "80",
                        "--irregularity-class", "5", "--seed", "1", "--dt", "0.001", "--json"],
                       capture_output=True, text=True, check=True)
    return json.loads(r.stdout)


@pytest.fixture(scope="module")
def simulated(shipped):
    return r400_reference(shipped)


@pytest.fixture(scope="module")
def reference(simulated):
    return simulate_peaks(simulated)


def safety_peaks(report):
    """The train's safety peaks of `simulate --json` under the train FMU's output names."""
    s = report["safety"]
    return {
        "train.train.derailment_coefficient_peak": s["derailment_coefficient"],
        "train.train.wheel_unloading_peak": s["wheel_unloading_ratio"],
        "train.train.wheelset_lateral_force_peak": 1e3 * s["wheelset_lateral_force_kn"],
        "train.train.carbody_lateral_acc_peak": s["carbody_lateral_acc_m_per_s2"],
        "train.train.carbody_vertical_acc_peak": s["carbody_vertical_acc_m_per_s2"],
    }


def peaks(system, step, *args):
    r = cosim(system, "--step", repr(step), "--json", "--output-interval", "1000", *args)
    report = json.loads(r.stdout)
    return {e["name"]: e["last"] for e in report["extremes"]}, report


# --- each FMU alone through fmpy ---------------------------------------------------------

STATIC = {
    # The bridge: a 100 kN wheel load at rest on the middle span (chainage 2848 m).
    "bridge": {"wheelset[0].s": 2848.0, "wheelset[0].Fy": -1.0e5, "speed_kmh": 80.0},
    # The train: at rest on rigid straight track (its inputs' start values).
    "train": {"speed_kmh": 80.0, "start_chainage_m": 100.0},
}


def fmpy_run(fmu, name, outputs, **kw):
    from fmpy import simulate_fmu

    return simulate_fmu(str(fmu), start_values=STATIC[name], output=outputs, **kw)


@pytest.mark.parametrize("version", [2, 3])
@pytest.mark.parametrize("name", ["bridge", "train"])
def test_fmpy_runs_each_fmu_alone_at_its_defaults_and_at_10_ms(shipped, shipped3, name, version):
    from fmpy import read_model_description

    fmu = (shipped if version == 2 else shipped3) / f"{name}.fmu"
    md = read_model_description(str(fmu))
    if name == "bridge":
        outputs = ["span[1].midspan_vertical_disp", "span[1].midspan_vertical_disp_peak",
                   "span[1].midspan_lateral_disp", "wheelset[0].rail_y"]
    else:
        outputs = [v.name for v in md.modelVariables if v.name.endswith(".Fy") and v.causality == "output"]
        outputs += ["wheelset[0].s", "train.wheelset_lateral_force_peak"]
    # Defaults: the DefaultExperiment's 10 s, at fmpy's default output interval (its
    # communication step: 16 ms here, 16 internal steps).
    default = fmpy_run(fmu, name, outputs)
    assert default["time"][-1] == pytest.approx(10.0)
    m = round((default["time"][1] - default["time"][0]) / 1e-3)
    assert m > 1
    at10 = fmpy_run(fmu, name, outputs, stop_time=1.0, output_interval=0.01)
    at1 = fmpy_run(fmu, name, outputs, stop_time=1.0, output_interval=0.001)
    assert len(at10) == 101 and len(at1) == 1001
    for o in outputs:
        for r in (default, at10):
            assert np.all(np.isfinite(r[o])), o
        # Held inputs: k internal steps of 1 ms are k communication steps of 1 ms.
        assert np.allclose(at10[o], at1[o][::10], rtol=1e-12, atol=1e-300), o
        n = 1000 // m + 1
        assert np.allclose(default[o][:n], at1[o][::m][:n], rtol=1e-12, atol=1e-300), o
    if name == "train":
        weight = sum(-default[o][-1] for o in outputs if o.endswith(".Fy"))
        from test_fmu_bridge_train import default_train_mass_kg

        assert abs(weight - default_train_mass_kg() * 9.81) < 0.005 * default_train_mass_kg() * 9.81
        assert default["wheelset[0].s"][-1] == pytest.approx(100.0 + 80.0 / 3.6 * 10.0, rel=1e-9)
    else:
        # A static load deflects the span (down: y up).
        assert default["span[1].midspan_vertical_disp"][-1] < -1e-4


# --- the shipped system ------------------------------------------------------------------


@pytest.mark.parametrize("step", [0.002, 0.005, 0.01])
def test_cosim_runs_the_shipped_system_at_2_5_and_10_ms(shipped, reference, simulated, step):
    """At the default extrapolation for the step (linear at 2 ms, none above), against
    simulate at 1 ms; worst deviation measured (docs/cosim.md): peak displacements 0.059 %
    at 2 ms, 5.7 % at 5 ms, 6.5 % at 10 ms; the train's safety peaks 0.84 % at 2 ms.
    Asserted: every peak 1 % at 2 ms (the acceptance), the displacements 10 % beyond."""
    got, report = peaks(shipped / "system.ssp", step)
    assert report["stop_time_s"] == pytest.approx(20.957)
    assert report["extrapolation_order"] == (1 if step == 0.002 else 0)
    bound = 0.01 if step == 0.002 else 0.10
    for k, v in reference.items():
        assert v > 1e-5 and abs(got[k] - v) <= bound * v, f"h = {step}: {k}: cosim {got[k]} vs simulate {v}"
    if step == 0.002:
        for k, v in safety_peaks(simulated).items():
            assert abs(got[k] - v) <= 0.01 * abs(v), f"h = {step}: {k}: cosim {got[k]} vs simulate {v}"


def libcosim_peaks(system, step, stop):
    from libcosimpy.CosimExecution import CosimExecution
    from test_shipped_system import libcosim_peaks as observe

    execution = CosimExecution.from_ssp_file(str(system), step_size=round(step * 1e9))
    return observe(execution, stop)


@pytest.mark.parametrize("step", [0.002, 0.01])
def test_libcosim_runs_the_shipped_system_at_2_and_10_ms(shipped, step):
    stop = 20.96  # a whole number of both steps
    got = libcosim_peaks(shipped / "system.ssp", step, stop)
    want, _ = peaks(shipped / "system.ssp", step, "--extrapolation", "0", "--stop", repr(stop))
    assert got
    for name, v in got.items():
        if name.endswith("_disp_peak") and want[name] > 0:
            assert abs(v - want[name]) <= 1e-9 * want[name], f"h = {step}: {name}: libcosim {v} vs cosim {want[name]}"


# --- what cosim records, and its memory --------------------------------------------------


def test_default_recording_is_what_users_read_and_star_is_everything(shipped, tmp_path):
    out = tmp_path / "default.csv"
    cosim(shipped / "system.ssp", "--stop", "0.01", "--out", str(out))
    header = next(csv.reader(open(out)))
    names = [h.split(" [")[0] for h in header[1:]]
    assert header[0] == "time_s"
    assert all(n.startswith(("bridge.span[", "bridge.pier[", "train.train.")) for n in names), names
    assert "bridge.span[1].midspan_lateral_disp_peak" in names
    assert {f"train.train.{p}_peak" for p in ("derailment_coefficient", "wheel_unloading",
                                              "wheelset_lateral_force", "carbody_lateral_acc",
                                              "carbody_vertical_acc")} <= set(names)
    every = tmp_path / "all.csv"
    cosim(shipped / "system.ssp", "--stop", "0.01", "--outputs", "*", "--out", str(every))
    all_names = [h.split(" [")[0] for h in next(csv.reader(open(every)))[1:]]
    assert set(names) < set(all_names)
    assert "train.wheelset[0].Fy" in all_names and "bridge.wheelset[0].rail_y" in all_names
    assert "train.speed_kmh" in all_names  # every Real variable, parameters too
    assert sum(1 for _ in open(every)) == 12  # header + t = 0 … 10 ms


def peak_rss_kib(*args):
    """Peak resident memory of one `curvebridge` process (KiB), through a fresh parent."""
    probe = ("import resource, subprocess, sys; subprocess.run(sys.argv[1:], check=True, "
             "stdout=subprocess.DEVNULL); print(resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss)")
    r = subprocess.run([sys.executable, "-c", probe, BIN, *args], capture_output=True, text=True, check=True)
    return int(r.stdout.strip())


def test_cosim_memory_does_not_grow_with_the_stop_time(shipped, tmp_path):
    """Every step recorded to a file (the default columns, 10 000 and 20 000 rows; held,
    the second run's rows alone would take 10 MB more): rows are streamed, so the peak
    memory is the same within 10 %."""
    rss = {}
    for stop in (10.0, 20.0):
        out = tmp_path / f"{stop}.csv"
        rss[stop] = peak_rss_kib("cosim", str(shipped / "system.ssp"), "--stop", repr(stop),
                                 "--out", str(out))
        assert sum(1 for _ in open(out)) == round(stop / 1e-3) + 2
    assert abs(rss[20.0] - rss[10.0]) <= 0.10 * rss[10.0], rss
