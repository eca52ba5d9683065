"""The generic FMI 2.0 layer through fmpy, on its test FMUs (crates/fmi2/examples):
validation, the Frýba moving-force case, the shared library's exports and links, state
save/restore, and the bad-input answers."""

import os
import shutil
import zipfile

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave
from fmpy.validation import validate_fmu

from test_fmu_common import (ALLOWED_LIBS, FMI2_CS_FUNCTIONS, exported_symbols, fryba_midspan,
                             linked_libraries, pack_test_fmus)


@pytest.fixture(scope="module")
def fmus(tmp_path_factory):
    return pack_test_fmus(tmp_path_factory.mktemp("test fmus"))


def test_fmpy_validation_reports_no_problem(fmus):
    for path in fmus.values():
        assert validate_fmu(str(path)) == []


def test_archive_layout_deflate_only_and_exports(fmus, tmp_path):
    for name, path in fmus.items():
        with zipfile.ZipFile(path) as z:
            names = z.namelist()
            assert "modelDescription.xml" in names
            assert f"binaries/linux64/{name}.so" in names
            assert "documentation/index.html" in names
            assert all(i.compress_type == zipfile.ZIP_DEFLATED for i in z.infolist())
            z.extract(f"binaries/linux64/{name}.so", tmp_path)
        so = tmp_path / "binaries" / "linux64" / f"{name}.so"
        assert exported_symbols(so) == FMI2_CS_FUNCTIONS
        libs = linked_libraries(so)
        assert all(any(a in lib for a in ALLOWED_LIBS) for lib in libs), libs


@pytest.mark.parametrize("alpha", [0.1, 0.5, 0.62, 1.25])
def test_moving_force_matches_fryba_within_1_percent_of_peak(fmus, alpha):
    """Frýba closed form (31 odd modes) vs the beam FMU (15 modes, RK4) under simulate_fmu:
    whole midspan history within 1 % of the peak; the DAF of docs/references.md §6.1's table."""
    L, EI, mu, P = 25.0, 2.87e9 * 2.9, 2303.0, 1.0e5
    f1 = np.pi / (2 * L ** 2) * np.sqrt(EI / mu)
    v = alpha * 2 * f1 * L
    T = L / v
    force = np.array([(0.0, P), (T, P)], dtype=[("time", float), ("F", float)])
    r = simulate_fmu(str(fmus["beam"]), stop_time=T, output_interval=T / 2000, input=force,
                     start_values={"v": v, "n_modes": 15}, output=["w_mid", "x_force"])
    exact = fryba_midspan(r["time"], v, L, EI, mu, P)
    peak = np.abs(exact).max()
    assert np.abs(r["w_mid"] - exact).max() < 0.01 * peak
    daf = r["w_mid"].max() / (P * L ** 3 / (48 * EI))
    table = {0.1: 1.097, 0.5: 1.705, 0.62: 1.732, 1.25: 1.284}[alpha]
    assert abs(daf - table) < 0.01 * table
    assert r["x_force"][-1] == pytest.approx(L, rel=1e-9)


def slave(path, name="A"):
    md = read_model_description(str(path))
    s = FMU2Slave(guid=md.guid, unzipDirectory=extract(str(path)),
                  modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    return md, s, vr


def test_two_instances_state_restore_and_serialisation_with_fmu2slave(fmus):
    md, a, vr = slave(fmus["oscillator"], "A")
    _, b, _ = slave(fmus["oscillator"], "B")
    for s in (a, b):
        s.instantiate()
        s.setupExperiment(startTime=0.0)
        s.enterInitializationMode()
        s.exitInitializationMode()
    a.setReal([vr["F"]], [2.0])
    t = 0.0
    for _ in range(50):
        a.doStep(t, 0.01)
        b.doStep(t, 0.01)
        t += 0.01
    state = a.getFMUstate()
    blob = a.serializeFMUstate(state)
    ref = []
    for k in range(30):
        a.doStep(t + k * 0.01, 0.01)
        ref.append(a.getReal([vr["x"]])[0])
    a.setFMUstate(state)
    redo = []
    for k in range(30):
        a.doStep(t + k * 0.01, 0.01)
        redo.append(a.getReal([vr["x"]])[0])
    assert redo == ref
    # The serialised state continues identically in the other instance.
    b.setFMUstate(b.deSerializeFMUstate(blob))
    other = []
    for k in range(30):
        b.doStep(t + k * 0.01, 0.01)
        other.append(b.getReal([vr["x"]])[0])
    assert other == ref
    a.freeFMUstate(state)
    for s in (a, b):
        s.terminate()
        s.freeInstance()


def test_wrong_guid_unknown_reference_and_nan_are_refused(fmus):
    md = read_model_description(str(fmus["oscillator"]))
    bad = FMU2Slave(guid="{not-the-guid}", unzipDirectory=extract(str(fmus["oscillator"])),
                    modelIdentifier="oscillator", instanceName="bad")
    with pytest.raises(Exception):
        bad.instantiate(loggingOn=False)
    # Missing resources: instantiate returns NULL (the logged reasons are checked in
    # crates/fmi2/tests/abi.rs).
    unzipped = extract(str(fmus["oscillator"]))
    shutil.rmtree(os.path.join(unzipped, "resources"))
    gone = FMU2Slave(guid=md.guid, unzipDirectory=unzipped, modelIdentifier="oscillator",
                     instanceName="gone")
    with pytest.raises(Exception):
        gone.instantiate()
    _, s, vr = slave(fmus["oscillator"])
    s.instantiate()
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    with pytest.raises(FMICallException):
        s.getReal([12345])
    s.reset()
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    with pytest.raises(FMICallException):
        s.setReal([vr["F"]], [float("nan")])
    s.freeInstance()
    assert md.coSimulation.canGetAndSetFMUstate and md.coSimulation.canSerializeFMUstate
