"""Fixtures of the co-simulation tests.

The FMUs come from ``make fmus`` (modelica/fmus.toml lists the CoSimulation
classes); a missing one is a failure, since the classes must be exportable.
"""
import shutil
import sys
import zipfile
from pathlib import Path

import fmpy
import numpy as np
import pytest

from pyharness.runner import run_scenario

HERE = Path(__file__).resolve().parent
REPO = HERE.parents[1]
FMU_DIR = REPO / "fmus"
COSIM_DIR = REPO / "cosim"

PLANT = "ArmTracking_CoSimulation_ArmPlant"
PD_CTRL = "ArmTracking_CoSimulation_PDController"
CTC_CTRL = "ArmTracking_CoSimulation_CTCController"
CTC_SINGLE = "ArmTracking_CoSimulation_ArmCTCRefAccel"
PD_SINGLE = "ArmTracking_Scenarios_ArmPD"


def fmu_path(stem):
    """Path of a built FMU; fails the test when it is missing."""
    p = FMU_DIR / f"{stem}.fmu"
    if not p.is_file():
        pytest.fail(f"{p} is missing: run `make fmus` first")
    return p


@pytest.fixture(scope="session")
def me_only_fmu(tmp_path_factory):
    """A copy of the PD controller FMU whose model description drops the CS interface."""
    src = fmu_path(PD_CTRL)
    dst = tmp_path_factory.mktemp("me_only") / "MEOnly.fmu"
    with zipfile.ZipFile(src) as zin, zipfile.ZipFile(dst, "w") as zout:
        for item in zin.infolist():
            data = zin.read(item.filename)
            if item.filename == "modelDescription.xml":
                text = data.decode()
                start = text.index("<CoSimulation")
                end = text.index(">", start) + 1
                if text[end - 2] != "/":  # <CoSimulation ...> ... </CoSimulation>
                    end = text.index("</CoSimulation>", end) + len("</CoSimulation>")
                data = (text[:start] + text[end:]).encode()
            zout.writestr(item, data)
    return dst


@pytest.fixture(scope="session")
def harness_motor_fmu(tmp_path_factory):
    """The harness tests' hand-written motor FMU (CS; fails when |i| > i_max)."""
    sys.path.insert(0, str(REPO / "tests" / "harness"))
    try:
        from harness_helpers import build_fixture_fmu
    finally:
        sys.path.pop(0)
    return build_fixture_fmu(tmp_path_factory.mktemp("harness_motor"))


STEPS = (4e-3, 2e-3, 1e-3, 5e-4)
GRID = 4e-3  # every step divides it: errors are taken at common communication points


def coupling_errors(cosim, ref_t, ref, signals=("qm1", "qm2")):
    """Max |coupled - single| over the common points t = k*GRID."""
    t = cosim.time
    k_ref = np.round(ref_t / GRID, 9)
    k_cos = np.round(t / GRID, 9)
    on_ref = np.isclose(k_ref, np.round(k_ref))
    on_cos = np.isclose(k_cos, np.round(k_cos))
    tr, tc = ref_t[on_ref], t[on_cos]
    n = min(len(tr), len(tc))
    assert n > 100 and np.allclose(tr[:n], tc[:n], atol=1e-9)
    return {s: float(np.max(np.abs(cosim[s][on_cos][:n] - np.asarray(ref[s])[on_ref][:n])))
            for s in signals}


def convergence_study(config, ref_t, ref, method, stop_time, record_property, title,
                      run=None, steps=STEPS):
    """Max |coupled - single| per step of ``steps``; ``run(config, step=, method=,
    stop_time=)`` is the engine (default the project's master). Prints the table."""
    from pyharness.cosim import run_cosim
    run = run or run_cosim
    rows = []
    for h in steps:
        r = run(config, step=h, method=method, stop_time=stop_time)
        rows.append((h, coupling_errors(r, ref_t, ref)))
    lines = [f"{title} ({method}, 0-{stop_time:g} s): max |coupled - single-FMU|",
             "  step [s]    qm1 [rad]     qm2 [rad]    ratio qm1  ratio qm2"]
    for i, (h, e) in enumerate(rows):
        ratio = ("" if i == 0 else
                 f"   {rows[i - 1][1]['qm1'] / e['qm1']:6.3f}     "
                 f"{rows[i - 1][1]['qm2'] / e['qm2']:6.3f}")
        lines.append(f"  {h:8.1e}  {e['qm1']:.4e}   {e['qm2']:.4e}{ratio}")
    table = "\n".join(lines)
    print("\n" + table)
    record_property(f"convergence {title} {method}", table)
    return rows


def check_first_order(rows, bound=0.01):
    for s in ("qm1", "qm2"):
        errs = [e[s] for _, e in rows]
        assert all(b < a for a, b in zip(errs, errs[1:])), (s, errs)
        for a, b in zip(errs, errs[1:]):
            # first order: halving the step halves the error (2 +- a margin for the
            # solver tolerance floor and the start-up transient)
            assert 1.6 < a / b < 2.7, (s, errs)
    assert max(rows[-1][1].values()) < bound


@pytest.fixture(scope="session")
def pd_reference():
    """(time, signals) of the single-FMU arm_pd scenario (the coupled PD's limit)."""
    fmu_path(PD_SINGLE)
    r = run_scenario("arm_pd", fmu_dir=FMU_DIR, write=False)
    return r.time, r.signals


@pytest.fixture(scope="session")
def ctc_reference():
    """(time, signals) of the single-FMU ArmCTCRefAccel (the coupled CTC's limit)."""
    res = fmpy.simulate_fmu(str(fmu_path(CTC_SINGLE)), stop_time=10.0, output_interval=1e-3,
                            relative_tolerance=1e-6, output=["qm1", "qm2", "qm1_ref"],
                            fmi_type="CoSimulation")
    return np.asarray(res["time"]), {k: np.asarray(res[k]) for k in ("qm1", "qm2", "qm1_ref")}
