"""Shared fixtures: each test model is exported once per session."""
import re
from concurrent.futures import ThreadPoolExecutor, wait
from pathlib import Path

import fmpy
import numpy as np
import pytest

from pyharness.exporter import build_fmu

MODELS = Path(__file__).with_name("models")


_FMU_CALL = re.compile(r'fmu\("([^"]+\.mo)", "([^"]+)"\)')
_WANTED = []


def pytest_collection_modifyitems(items):
    # the models the selected tests will ask for, so they can be built in parallel
    seen = set()
    for item in items:
        path = Path(str(item.fspath))
        if path.parent == Path(__file__).parent and path not in seen:
            seen.add(path)
            _WANTED.extend(_FMU_CALL.findall(path.read_text()))


class _Builder:
    """Builds each (file, class) once; gcc dominates, so two threads halve the wait."""

    def __init__(self, out):
        self.out, self.futures = out, {}
        self.pool = ThreadPoolExecutor(max_workers=2)

    def submit(self, mo, cls):
        key = (mo, cls)
        if key not in self.futures:
            self.futures[key] = self.pool.submit(build_fmu, MODELS / mo, cls, self.out / cls)
        return self.futures[key]

    def __call__(self, mo, cls):
        return str(self.submit(mo, cls).result())

    def wait_all(self):
        wait(list(self.futures.values()))


@pytest.fixture(scope="session")
def fmu(tmp_path_factory):
    """fmu("File.mo", "Class") -> path of the FMU, built once per session."""
    b = _Builder(tmp_path_factory.mktemp("exporter_fmus"))
    for key in dict.fromkeys(_WANTED):
        b.submit(*key)
    yield b
    b.pool.shutdown(wait=True, cancel_futures=True)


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
