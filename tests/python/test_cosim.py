"""`curvebridge cosim` on FMUs made by a third-party exporter (PythonFMU, built here from
PyPI's package), against closed forms, plus the errors for malformed systems.

References (each test states its tolerance):
- Integrator x' = u fed by a source u = cos t, Jacobi at step h: the discrete answer is
  exactly x_N = h * sum_{k=0}^{N-1} cos(k h) (Gauss-Seidel, source first: k = 1..N).
- Two integrators coupled into x' = -y, y' = x (x(0) = 1): with z = x + i y, Jacobi is
  z_N = (1 + i h)^N, Gauss-Seidel is symplectic Euler (matrix [[1, -h], [h, 1 - h^2]])^N,
  the converged iterative (implicit) coupling is z_N = (1 - i h)^-N; all tend to e^{i t}.
"""

import csv
import json
import os
import subprocess
import sys
import zipfile
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
BIN = os.environ.get("CURVEBRIDGE_BIN", str(ROOT / "target" / "release" / "curvebridge"))

INTEGRATOR = '''
from pythonfmu import Fmi2Causality, Fmi2Variability, Fmi2Slave, Real

class Integrator(Fmi2Slave):
    """x' = k u, exact over a step for the constant input u."""
    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.u = 0.0
        self.x = 0.0
        self.k = 1.0
        self.register_variable(Real("u", causality=Fmi2Causality.input))
        self.register_variable(Real("x", causality=Fmi2Causality.output))
        self.register_variable(Real("k", causality=Fmi2Causality.parameter, variability=Fmi2Variability.tunable))
        self.register_variable(Real("x0", causality=Fmi2Causality.parameter, variability=Fmi2Variability.fixed,
                                    getter=lambda: self.x, setter=self._set_x0))
    def _set_x0(self, v):
        self.x = v
    def do_step(self, t, h):
        self.x += self.k * self.u * h
        return True
'''

SOURCE = '''
import math
from pythonfmu import Fmi2Causality, Fmi2Slave, Real

class Source(Fmi2Slave):
    """y = cos(t) at the communication point; fails a step that starts at t >= t_fail."""
    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.y = 1.0
        self.t_fail = 1e300
        self.register_variable(Real("y", causality=Fmi2Causality.output))
        self.register_variable(Real("t_fail", causality=Fmi2Causality.parameter))
    def do_step(self, t, h):
        if t >= self.t_fail - 1e-12:
            return False
        self.y = math.cos(t + h)
        return True
'''

COUNTER = '''
from pythonfmu import Fmi2Causality, Fmi2Variability, Fmi2Slave, Integer

class Counter(Fmi2Slave):
    """An Integer input, for type-mismatch errors."""
    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.n = 0
        self.register_variable(Integer("n", causality=Fmi2Causality.input, variability=Fmi2Variability.discrete))
    def do_step(self, t, h):
        return True
'''


def build_fmu(dest: Path, name: str, text: str, *flags: str) -> Path:
    src = dest / f"{name}.py"
    src.write_text(text)
    subprocess.run(
        [sys.executable, "-m", "pythonfmu", "build", "-f", str(src), "-d", str(dest), "--no-external-tool", *flags],
        check=True,
        capture_output=True,
    )
    return dest / f"{name}.fmu"


@pytest.fixture(scope="module")
def fmus(tmp_path_factory):
    d = tmp_path_factory.mktemp("fmus")
    stateless = d / "stateless"
    stateless.mkdir()
    return {
        "Integrator": build_fmu(d, "Integrator", INTEGRATOR, "--handle-state"),
        "Source": build_fmu(d, "Source", SOURCE, "--handle-state"),
        "Counter": build_fmu(d, "Counter", COUNTER),
        "Stateless": build_fmu(stateless, "Integrator", INTEGRATOR),
    }


def ssd(components, connections, params=(), stop=1.0, extra=""):
    comps = "\n".join(f'<ssd:Component name="{n}" source="{s}" type="application/x-fmu-sharedlibrary"/>'
                      for n, s in components)
    conns = "\n".join(f'<ssd:Connection startElement="{a}" startConnector="{b}" endElement="{c}" endConnector="{d}"/>'
                      for a, b, c, d in connections)
    ps = "\n".join(f'<ssv:Parameter name="{n}"><ssv:Real value="{v!r}"/></ssv:Parameter>' for n, v in params)
    binding = (f'<ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues>'
               f'<ssv:ParameterSet version="1.0" name="p"><ssv:Parameters>{ps}</ssv:Parameters></ssv:ParameterSet>'
               f'</ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>') if params else ""
    return f'''<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
  xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
  xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="test">
  <ssd:System name="test">{binding}
    <ssd:Elements>{comps}</ssd:Elements>
    <ssd:Connections>{conns}</ssd:Connections>{extra}
  </ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime="{stop!r}"/>
</ssd:SystemStructureDescription>'''


def write_dir(tmp: Path, text: str) -> Path:
    tmp.mkdir(parents=True, exist_ok=True)
    (tmp / "SystemStructure.ssd").write_text(text)
    return tmp


def cosim(system, *args, check=True):
    env = dict(os.environ, CURVEBRIDGE_PYTHON=sys.executable)
    r = subprocess.run([BIN, "cosim", str(system), *args], capture_output=True, text=True, env=env, timeout=300)
    if check:
        assert r.returncode == 0, r.stderr
    return r


def read_csv(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}


def oscillator(tmp, fmus):
    return write_dir(tmp, ssd(
        [("a", fmus["Integrator"]), ("b", fmus["Integrator"])],
        [("a", "x", "b", "u"), ("b", "x", "a", "u")],
        params=[("a.k", -1.0), ("a.x0", 1.0)],
    ))


def test_integrator_of_cosine_source_is_the_exact_discrete_sum(tmp_path, fmus):
    """Tolerance 1e-12 absolute: the FMUs add the same terms in the same order."""
    system = write_dir(tmp_path / "sys", ssd(
        [("src", fmus["Source"]), ("int", fmus["Integrator"])],
        [("src", "y", "int", "u")],
    ))
    h, n = 0.01, 100
    k = np.arange(n + 1)
    for alg, terms in [("jacobi", k[:-1]), ("gauss-seidel", k[1:])]:
        out = tmp_path / f"{alg}.csv"
        cosim(system, "--step", str(h), "--algorithm", alg, "--out", str(out))
        x = read_csv(out)["int.x"]
        assert len(x) == n + 1
        assert abs(x[-1] - h * np.cos(terms * h).sum()) < 1e-12, alg


def test_coupled_oscillator_matches_closed_forms(tmp_path, fmus):
    """Each algorithm against its own closed form (1e-12; iterative 1e-9 at tolerance
    1e-12), and all within 1e-3 of x = cos t, y = sin t at t = 1 s (h = 1 ms)."""
    system = oscillator(tmp_path / "sys", fmus)
    h, n = 1e-3, 1000
    gs = np.linalg.matrix_power(np.array([[1.0, -h], [h, 1.0 - h * h]]), n) @ np.array([1.0, 0.0])
    expected = {
        "jacobi": (1 + 1j * h) ** n,
        "gauss-seidel": complex(gs[0], gs[1]),
        "iterative": (1 - 1j * h) ** -n,
    }
    for alg, z in expected.items():
        r = cosim(system, "--algorithm", alg, "--tolerance", "1e-12", "--json")
        report = json.loads(r.stdout)
        last = {e["name"]: e["last"] for e in report["extremes"]}
        tol = 1e-9 if alg == "iterative" else 1e-12
        assert abs(last["a.x"] - z.real) < tol and abs(last["b.x"] - z.imag) < tol, (alg, last, z)
        assert abs(last["a.x"] - np.cos(1.0)) < 1e-3 and abs(last["b.x"] - np.sin(1.0)) < 1e-3
        assert report["steps"] == n
        if alg == "iterative":
            assert report["unconverged_steps"] == 0 and report["iterations_max"] >= 2


def test_ssp_archive_with_referenced_ssv_and_output_interval(tmp_path, fmus):
    """A zipped .ssp with the FMU inside and the parameters in a .ssv; rows every 0.1 s."""
    text = ssd(
        [("a", "resources/Integrator.fmu"), ("b", "resources/Integrator.fmu")],
        [("a", "x", "b", "u"), ("b", "x", "a", "u")],
        extra="",
    ).replace("<ssd:Elements>", '<ssd:ParameterBindings><ssd:ParameterBinding source="resources/p.ssv"/>'
              '</ssd:ParameterBindings><ssd:Elements>')
    ssv = '''<ssv:ParameterSet xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="p">
<ssv:Parameters><ssv:Parameter name="a.k"><ssv:Real value="-1"/></ssv:Parameter>
<ssv:Parameter name="a.x0"><ssv:Real value="1"/></ssv:Parameter></ssv:Parameters></ssv:ParameterSet>'''
    archive = tmp_path / "osc.ssp"
    with zipfile.ZipFile(archive, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("SystemStructure.ssd", text)
        z.writestr("resources/p.ssv", ssv)
        z.write(fmus["Integrator"], "resources/Integrator.fmu")
    out = tmp_path / "r.csv"
    cosim(archive, "--output-interval", "0.1", "--outputs", "b.x", "--out", str(out))
    data = read_csv(out)
    assert list(data) == ["time_s", "b.x"]
    assert np.allclose(data["time_s"], np.linspace(0, 1, 11), atol=1e-12)
    assert abs(data["b.x"][-1] - ((1 + 1e-3j) ** 1000).imag) < 1e-12


def test_failing_step_names_fmu_time_and_status(tmp_path, fmus):
    system = write_dir(tmp_path / "sys", ssd(
        [("src", fmus["Source"]), ("int", fmus["Integrator"])],
        [("src", "y", "int", "u")],
        params=[("src.t_fail", 0.5)],
    ))
    r = cosim(system, "--step", "0.1", check=False)
    assert r.returncode != 0
    err = r.stderr.strip().splitlines()[-1]
    assert err.startswith("error:") and "'src'" in err and "fmi2DoStep" in err and "t = 0.5" in err, err
    assert "fmi2Error" in err or "fmi2Discard" in err, err


@pytest.mark.parametrize("case, needle", [
    ("missing_fmu", "does not exist"),
    ("unknown_connector", "unknown connector"),
    ("causality", "causality mismatch"),
    ("type", "type mismatch"),
    ("dangling", "dangling connection"),
    ("bad_xml", "not a valid SSP"),
    ("no_system", "does not exist"),
    ("stateless_iterative", "canGetAndSetFMUstate"),
])
def test_malformed_systems_give_one_line_errors(tmp_path, fmus, case, needle):
    i, s, c = fmus["Integrator"], fmus["Source"], fmus["Counter"]
    args = []
    systems = {
        "missing_fmu": ssd([("a", tmp_path / "nope.fmu")], []),
        "unknown_connector": ssd([("s", s), ("a", i)], [("s", "yy", "a", "u")]),
        "causality": ssd([("s", s), ("a", i)], [("a", "u", "s", "y")]),
        "type": ssd([("s", s), ("n", c)], [("s", "y", "n", "n")]),
        "dangling": ssd([("s", s)], [("s", "y", "ghost", "u")]),
        "bad_xml": ssd([("s", s)], [])[:-40],
        "stateless_iterative": ssd([("s", s), ("a", fmus["Stateless"])], [("s", "y", "a", "u")]),
    }
    if case == "no_system":
        system = tmp_path / "missing.ssp"
    else:
        system = write_dir(tmp_path / case, systems[case])
    if case == "stateless_iterative":
        args = ["--algorithm", "iterative"]
    r = cosim(system, *args, check=False)
    assert r.returncode != 0
    lines = r.stderr.strip().splitlines()
    assert lines and lines[-1].startswith("error:") and needle in lines[-1], r.stderr


def test_ctrl_c_stops_with_an_error_line(tmp_path, fmus):
    """SIGINT mid-run: the loop stops after the current step, frees the FMUs, exits 1."""
    import signal
    import time
    system = oscillator(tmp_path / "sys", fmus)
    env = dict(os.environ, CURVEBRIDGE_PYTHON=sys.executable)
    p = subprocess.Popen([BIN, "cosim", str(system), "--stop", "1000", "--json"],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
    # Long enough for the FMUs (PythonFMU: libpython) to load and the loop, which installs
    # the handler, to start, also on a loaded machine (1.5 s was not, at load 24).
    time.sleep(5.0)
    p.send_signal(signal.SIGINT)
    out, err = p.communicate(timeout=60)
    assert p.returncode == 1
    assert err.strip().splitlines()[-1].startswith("error:") and "interrupted at t =" in err, err


def test_set_overrides_ssd_parameters(tmp_path, fmus):
    """--set a.x0=2 scales the linear oscillator's answer by 2 (1e-12); bad --set is named."""
    system = oscillator(tmp_path / "sys", fmus)
    r = cosim(system, "--set", "a.x0=2", "--json")
    last = {e["name"]: e["last"] for e in json.loads(r.stdout)["extremes"]}
    z = 2 * (1 + 1e-3j) ** 1000
    assert abs(last["a.x"] - z.real) < 1e-12 and abs(last["b.x"] - z.imag) < 1e-12
    for bad, needle in [("a.x0=abc", "not a valid Real"), ("c.x0=1", "does not start with a component"),
                        ("a.nope=1", "no variable 'nope'"), ("a.x=1", "causality mismatch")]:
        r = cosim(system, "--set", bad, check=False)
        assert r.returncode == 1 and needle in r.stderr, (bad, r.stderr)


def test_output_patterns(tmp_path, fmus):
    """--outputs with * selects every matching Real variable, in system order."""
    system = oscillator(tmp_path / "sys", fmus)
    out = tmp_path / "r.csv"
    cosim(system, "--outputs", "*.x,a.k", "--output-interval", "0.5", "--out", str(out))
    assert list(read_csv(out)) == ["time_s", "a.x", "b.x", "a.k"]
    r = cosim(system, "--outputs", "*.nothing", check=False)
    assert r.returncode == 1 and "matches no Real variable" in r.stderr
