"""The coupled result approaches the single-FMU result as the communication step shrinks.

Plant FMU + PD controller FMU against the arm_pd scenario (Scenarios.ArmPD,
one FMU, same parameters), and plant + PD + computed-torque (reference-
acceleration variant) FMUs against CoSimulation.ArmCTCRefAccel. A fixed-step
master with zero-order hold is first order: the max error on qm1, qm2 must
fall at every halving of the step, by a factor near 2. The tables are printed
(``pytest -s``) and attached to the test report.
"""
import fmpy
import numpy as np
import pytest

from pyharness.cosim import run_cosim
from pyharness.runner import run_scenario

from cosim_helpers import CTC_SINGLE, FMU_DIR, fmu_path, PD_CTRL, PD_SINGLE, PLANT, CTC_CTRL

STEPS = (4e-3, 2e-3, 1e-3, 5e-4)
GRID = 4e-3  # every step divides it: errors are taken at common communication points


def _errors(cosim, ref_t, ref, signals=("qm1", "qm2")):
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


def _study(config, ref_t, ref, method, stop_time, record_property, title):
    rows = []
    for h in STEPS:
        r = run_cosim(config, step=h, method=method, stop_time=stop_time)
        rows.append((h, _errors(r, ref_t, ref)))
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


def _check_first_order(rows, bound=0.01):
    for s in ("qm1", "qm2"):
        errs = [e[s] for _, e in rows]
        assert all(b < a for a, b in zip(errs, errs[1:])), (s, errs)
        for a, b in zip(errs, errs[1:]):
            # first order: halving the step halves the error (2 +- a margin for the
            # solver tolerance floor and the start-up transient)
            assert 1.6 < a / b < 2.7, (s, errs)
    assert max(rows[-1][1].values()) < bound


@pytest.fixture(scope="module")
def pd_reference():
    fmu_path(PD_SINGLE)
    r = run_scenario("arm_pd", fmu_dir=FMU_DIR, write=False)
    return r.time, r.signals


@pytest.fixture(scope="module")
def ctc_reference():
    res = fmpy.simulate_fmu(str(fmu_path(CTC_SINGLE)), stop_time=10.0, output_interval=1e-3,
                            relative_tolerance=1e-6, output=["qm1", "qm2", "qm1_ref"],
                            fmi_type="CoSimulation")
    return np.asarray(res["time"]), {k: np.asarray(res[k]) for k in ("qm1", "qm2", "qm1_ref")}


def test_pd_gauss_seidel_converges_first_order(pd_reference, record_property):
    for s in (PLANT, PD_CTRL):
        fmu_path(s)
    rows = _study("arm_pd", *pd_reference, "gauss-seidel", 10.0, record_property,
                  "plant + PD vs arm_pd")
    _check_first_order(rows)


def test_pd_jacobi_converges_first_order(pd_reference, record_property):
    rows = _study("arm_pd", *pd_reference, "jacobi", 10.0, record_property,
                  "plant + PD vs arm_pd")
    # Jacobi: the controller's voltage read after its step used the plant's angles of the
    # step before (the PD has direct feedthrough), one step more delay than Gauss-Seidel
    # with the controller first, hence a larger constant in front of h on the shoulder
    _check_first_order(rows, bound=0.02)


def test_ctc_refaccel_converges_first_order(ctc_reference, record_property):
    fmu_path(CTC_CTRL)
    rows = _study("arm_ctc_refaccel", *ctc_reference, "gauss-seidel", 10.0, record_property,
                  "plant + PD + CTC vs ArmCTCRefAccel")
    _check_first_order(rows)


def test_ctc_refaccel_single_fmu_tracks(ctc_reference):
    """The variant still does the computed torque's job: small errors while holding."""
    t, sig = ctc_reference
    err = np.abs(sig["qm1_ref"] - sig["qm1"])
    hold = (t > 0.5) & (t < 1.0)  # first hold phase, after the start-up transient
    assert err[hold].max() < 0.05
    err2 = np.abs(sig["qm1_ref"] - sig["qm2"])
    assert err2[hold].max() < 0.05


def test_initial_outputs_are_consistent():
    """At t = 0 the controller's recorded voltage follows the plant's initial state."""
    r = run_cosim("arm_pd", step=1e-3, stop_time=0.01)
    assert r.time[0] == 0.0 and len(r.time) == 11
    assert np.isclose(r.time[-1], 0.01)
    # plant at rest at q = 0, reference at its lower level 0: PD output 0
    assert r["v1"][0] == pytest.approx(0.0, abs=1e-12)
    assert r.metadata["master"]["init_sweeps"] >= 2
