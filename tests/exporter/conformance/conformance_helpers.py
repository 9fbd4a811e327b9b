"""The conformance suite: one small model per rule of the Modelica Language Specification.

Each test module is named after a chapter of the specification (``test_s08_when.py`` for
chapter 8, equations and when-equations, ...), each model lives in ``models/<Topic>.mo`` and
each test compares the FMU, in Model Exchange and in Co-Simulation, with a reference computed
independently of the exporter: a closed form, an event-by-event NumPy loop, or scipy on
equations written by hand. A rule the exporter does not translate is tested to be refused
with ``file:line: unsupported construct``; a model the specification forbids, to be refused
with ``file:line`` and the rule.
"""
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import fmpy
import numpy as np
import pytest

from pyharness.exporter import build_fmu

MODELS = Path(__file__).with_name("models")
BOTH = pytest.mark.parametrize("fmi_type", ["ModelExchange", "CoSimulation"])


class _Builder:
    def __init__(self, out):
        self.out, self.futures = out, {}
        self.pool = ThreadPoolExecutor(max_workers=2)

    def __call__(self, mo, cls):
        key = (mo, cls)
        if key not in self.futures:
            self.futures[key] = self.pool.submit(build_fmu, MODELS / mo, cls, self.out / cls)
        return str(self.futures[key].result())


@pytest.fixture(scope="session")
def cfmu(tmp_path_factory):
    """cfmu("File.mo", "Class") -> path of the FMU built from conformance/models, once."""
    b = _Builder(tmp_path_factory.mktemp("conformance_fmus"))
    yield b
    b.pool.shutdown(wait=True, cancel_futures=True)


def export(mo, cls, out):
    """Build without the session cache (for models that must be refused)."""
    return build_fmu(MODELS / mo, cls, out)


def simulate(path, names, stop=1.0, dt=0.01, fmi_type="ModelExchange", **kw):
    """Simulate and return {name: array} plus 'time' (ME at rtol 1e-8 unless given)."""
    if fmi_type == "ModelExchange":
        kw.setdefault("relative_tolerance", 1e-8)
    r = fmpy.simulate_fmu(path, stop_time=stop, output_interval=dt, fmi_type=fmi_type,
                          output=list(names), **kw)
    return {n: np.asarray(r[n], dtype=float) for n in r.dtype.names}


def line_in(mo, text):
    """The line of models/<mo> that contains `text`, which must occur once (refusals name it)."""
    lines = (MODELS / mo).read_text().splitlines()
    hits = [k for k, line in enumerate(lines, 1) if text in line]
    assert len(hits) == 1, (text, hits)
    return hits[0]


def assert_refused(tmp_path, mo, cls, marker, kind, what=None, sep=":"):
    """Exporting `cls` raises `kind` naming models/<mo> at the line holding `marker` as
    `<mo>:<line><sep>` (and `what`, if given); returns the message."""
    with pytest.raises(kind) as exc:
        export(mo, cls, tmp_path)
    msg = str(exc.value)
    assert f"{mo}:{line_in(mo, marker)}{sep}" in msg, msg
    if what is not None:
        assert what in msg, msg
    return msg


def vals(r, t, name, n):
    """The elements name[1..n] at time t, as an array."""
    return np.array([at(r, t, f"{name}[{i}]") for i in range(1, n + 1)])


def at(res, t, name):
    """Value of `name` at the last output row with time == t (after any event there)."""
    idx = np.where(np.isclose(res["time"], t, rtol=0, atol=1e-9))[0]
    assert idx.size, f"no output at t={t}"
    return res[name][idx[-1]]
