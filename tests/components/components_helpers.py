"""Fixtures of the component tests: each Examples FMU simulated once per session.

The FMUs are built by ``make fmus`` into ``fmus/``; a missing FMU is a test
failure (the components must be exportable), not a skip.
"""

import pathlib
import sys
import xml.etree.ElementTree as ET
import zipfile

import numpy as np
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

FMU_DIR = ROOT / "fmus"


def fmu_path(stem):
    path = FMU_DIR / f"{stem}.fmu"
    if not path.is_file():
        pytest.fail(f"{path} is missing: run `make fmus` first")
    return path


def simulate(stem, outputs, *, start_values=None, fmi_type="CoSimulation", stop_time=None,
             output_interval=None, rtol=1e-8):
    """Simulate one FMU with fmpy; returns fmpy's structured array."""
    import fmpy
    if output_interval is None:
        # fmpy's own default (stop/500) differs between ME and CS; use the
        # experiment annotation's Interval so both record the same grid.
        de = model_description(stem).find("DefaultExperiment")
        output_interval = float(de.get("stepSize"))
    return fmpy.simulate_fmu(str(fmu_path(stem)), fmi_type=fmi_type, output=list(outputs),
                             start_values=dict(start_values or {}), stop_time=stop_time,
                             output_interval=output_interval, relative_tolerance=rtol,
                             validate=False)


def model_description(stem):
    with zipfile.ZipFile(fmu_path(stem)) as z:
        return ET.fromstring(z.read("modelDescription.xml"))


def start_value(stem, name):
    """Default (start) value of a scalar variable in the modelDescription."""
    for sv in model_description(stem).iter("ScalarVariable"):
        if sv.get("name") == name:
            return float(sv.find("Real").get("start"))
    raise KeyError(f"{name} not in {stem}")


class _Cache:
    """Each (FMU, settings) combination simulated at most once per session."""

    def __init__(self):
        self._runs = {}

    def __call__(self, stem, outputs, **kw):
        key = (stem, tuple(outputs), repr(sorted((k, repr(v)) for k, v in kw.items())))
        if key not in self._runs:
            self._runs[key] = simulate(stem, outputs, **kw)
        return self._runs[key]


@pytest.fixture(scope="session")
def sim():
    return _Cache()


def max_abs(a):
    return float(np.max(np.abs(np.asarray(a, dtype=float))))
