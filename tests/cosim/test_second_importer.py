"""A second importer: every FMU of modelica/fmus.toml on ecos equals fmpy's Co-Simulation.

ecos (C++) and fmpy (Python) drive the same FMU at its DefaultExperiment with the same
communication step and no tolerance or stop time of their own (tools/cross_importer.py
explains the set-up); ecos accumulates its time, so its communication points land up to
~1e-12 s off the grid k*h. The FMU must not care: every output stays within
1e-9 of its range (plus 1e-12 of round-off of signals that are themselves round-off).
Before the solver kept a located state event across communication points, ArmCTCFFC's
tau1 differed by 6e-4 N.m (1.2e-3 of its range) and ArmCTCRefAccel's tau2 by 3.6e-5 of its.
"""
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "tools"))
from cross_importer import compare, fmu_list  # noqa: E402

sys.path.pop(0)

FMUS = fmu_list()


@pytest.mark.parametrize("path", FMUS, ids=[p.stem for p in FMUS])
def test_ecos_equals_fmpy(path):
    if not path.is_file():
        pytest.fail(f"{path} is missing: run `make fmus` first")
    r = compare(path)
    assert r["samples_ecos"] == r["samples_fmpy"]
    assert r["tube_ratio"] <= 1.0, r
