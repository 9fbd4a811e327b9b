"""The coupled result approaches the single-FMU result as the communication step shrinks.

Plant FMU + PD controller FMU against the arm_pd scenario (Scenarios.ArmPD,
one FMU, same parameters), and plant + PD + computed-torque (reference-
acceleration variant) FMUs against CoSimulation.ArmCTCRefAccel. A fixed-step
master with zero-order hold is first order: the max error on qm1, qm2 must
fall at every halving of the step, by a factor near 2. The tables are printed
(``pytest -s``) and attached to the test report.
"""
import numpy as np
import pytest

from pyharness.cosim import run_cosim

from cosim_helpers import (CTC_SINGLE, FMU_DIR, fmu_path, PD_CTRL, PD_SINGLE, PLANT, CTC_CTRL,
                           STEPS, check_first_order, convergence_study)


def test_pd_gauss_seidel_converges_first_order(pd_reference, record_property):
    for s in (PLANT, PD_CTRL):
        fmu_path(s)
    rows = convergence_study("arm_pd", *pd_reference, "gauss-seidel", 10.0, record_property,
                  "plant + PD vs arm_pd")
    check_first_order(rows)


def test_pd_jacobi_converges_first_order(pd_reference, record_property):
    rows = convergence_study("arm_pd", *pd_reference, "jacobi", 10.0, record_property,
                  "plant + PD vs arm_pd")
    # Jacobi: the controller's voltage read after its step used the plant's angles of the
    # step before (the PD has direct feedthrough), one step more delay than Gauss-Seidel
    # with the controller first, hence a larger constant in front of h on the shoulder
    check_first_order(rows, bound=0.02)


def test_ctc_refaccel_converges_first_order(ctc_reference, record_property):
    fmu_path(CTC_CTRL)
    rows = convergence_study("arm_ctc_refaccel", *ctc_reference, "gauss-seidel", 10.0, record_property,
                  "plant + PD + CTC vs ArmCTCRefAccel")
    check_first_order(rows)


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
