"""Shared fixtures: each test model is exported once per session."""
from pathlib import Path

import fmpy
import numpy as np
import pytest

from pyharness.exporter import build_fmu

MODELS = Path(__file__).with_name("models")


@pytest.fixture(scope="session")
def fmu(tmp_path_factory):
    """fmu("File.mo", "Class") -> path of the FMU, built once per session."""
    out = tmp_path_factory.mktemp("exporter_fmus")
    cache = {}

    def get(mo, cls):
        key = (mo, cls)
        if key not in cache:
            cache[key] = str(build_fmu(MODELS / mo, cls, out))
        return cache[key]
    return get


def simulate(path, names, stop=1.0, dt=0.01, fmi_type="ModelExchange", **kw):
    """Simulate and return {name: array} plus 'time'."""
    kw.setdefault("relative_tolerance", 1e-8 if fmi_type == "ModelExchange" else None)
    if kw["relative_tolerance"] is None:
        del kw["relative_tolerance"]
    r = fmpy.simulate_fmu(path, stop_time=stop, output_interval=dt, fmi_type=fmi_type,
                          output=list(names), **kw)
    return {n: np.asarray(r[n], dtype=float) for n in r.dtype.names}


def at(res, t, name):
    """Value of `name` at the last output row with time == t (after any event)."""
    idx = np.where(np.isclose(res["time"], t, rtol=0, atol=1e-9))[0]
    assert idx.size, f"no output at t={t}"
    return res[name][idx[-1]]


BOTH = pytest.mark.parametrize("fmi_type", ["ModelExchange", "CoSimulation"])
