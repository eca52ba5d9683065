"""`curvebridge cosim` on FMUs made by curvebridge's own FMI 2.0 export layer (the
generic test FMUs of crates/fmi2/examples), so both sides of the project's FMI code meet.

References:
- Free damped mass-spring m x'' + c x' + k x = 0 (oscillator.fmu defaults m = 1 kg,
  k = 100 N/m, c = 0.5 N s/m, x0 = 0.01 m): x = x0 e^{-zeta w t}(cos w_d t + zeta w / w_d
  sin w_d t). The FMU integrates with RK4 sub-steps of 0.05 periods: tolerance 1e-4 x0.
- A panic inside the model becomes fmi2Fatal in the FMU; the master reports it, frees
  nothing more (the standard allows no call after fmi2Fatal) and exits 1 without crashing.
"""

import json

import numpy as np
import pytest

from test_cosim import cosim, read_csv, ssd, write_dir
from test_fmu_common import pack_test_fmus


@pytest.fixture(scope="module")
def layer_fmus(tmp_path_factory):
    return pack_test_fmus(tmp_path_factory.mktemp("layer"))


def test_free_oscillator_matches_closed_form(tmp_path, layer_fmus):
    system = write_dir(tmp_path / "sys", ssd([("osc", layer_fmus["oscillator"])], [], stop=2.0))
    out = tmp_path / "r.csv"
    cosim(system, "--step", "0.01", "--out", str(out), "--outputs", "osc.x")
    d = read_csv(out)
    t, x = d["time_s"], d["osc.x [m]"]
    m, k, c, x0 = 1.0, 100.0, 0.5, 0.01
    w = np.sqrt(k / m)
    zeta = c / (2 * np.sqrt(k * m))
    wd = w * np.sqrt(1 - zeta ** 2)
    exact = x0 * np.exp(-zeta * w * t) * (np.cos(wd * t) + zeta * w / wd * np.sin(wd * t))
    assert len(t) == 201
    assert np.max(np.abs(x - exact)) < 1e-4 * x0


def test_parameters_from_the_ssd_and_set_reach_the_fmu(tmp_path, layer_fmus):
    """The first zero of x(t) is at t0 = (pi/2 + atan(zeta w / w_d)) / w_d: with k = 400 N/m
    from the SSD it lies in the recorded step after t0 (h = 1 ms); --set osc.k=25 moves it
    past the end of the run (0.2 s)."""
    system = write_dir(tmp_path / "sys", ssd([("osc", layer_fmus["oscillator"])], [],
                                             params=[("osc.k", 400.0)], stop=0.2))
    h = 1e-3
    for extra, k in [([], 400.0), (["--set", "osc.k=25"], 25.0)]:
        out = tmp_path / f"r{k}.csv"
        cosim(system, "--step", str(h), "--out", str(out), "--outputs", "osc.x", *extra)
        d = read_csv(out)
        w = np.sqrt(k)
        zeta = 0.5 / (2 * w)
        wd = w * np.sqrt(1 - zeta ** 2)
        t0 = (np.pi / 2 + np.arctan(zeta * w / wd)) / wd
        negative = d["osc.x [m]"] < 0
        if t0 < 0.2:
            first = d["time_s"][np.argmax(negative)]
            assert t0 < first <= t0 + h + 1e-12, (k, first, t0)
        else:
            assert not negative.any(), k


def test_panic_in_model_is_reported_as_fatal(tmp_path, layer_fmus):
    system = write_dir(tmp_path / "sys", ssd([("osc", layer_fmus["oscillator"])], [],
                                             params=[("osc.fault", 2.0)], stop=1.0))
    r = cosim(system, "--step", "0.1", check=False)
    assert r.returncode == 1
    err = r.stderr.strip().splitlines()[-1]
    assert err.startswith("error:") and "fmi2Fatal" in err and "'osc'" in err and "t = 0 s" in err, err
    assert "panic" in err, err
