"""Scenarios against the independent scipy closed loops of
``pyharness.reference.closed_loop`` and ME against CS of each FMU."""

import numpy as np
import pytest

from pyharness.reference import closed_loop as cl
from pyharness.reference import motor as rm
from pyharness.reference.params import (ARM_ACCURATE, ARM_NOMINAL, DISTURBANCE,
                                        MOTOR_ACCURATE, MOTOR_NOMINAL)
from pyharness.reference.trajectory import PickAndPlace

REF = PickAndPlace(0.0, 10.0, 0.0, 1.0, 1.5, 0.3)
PD = dict(control="pd", Kp=9.42, Kd=0.0345, references=REF)
ARM_CASES = {
    "arm_open_loop": dict(control="open_loop", open_loop_voltage=1.0),
    "arm_pd": PD,
    "arm_ctc": dict(PD, computed_torque=ARM_NOMINAL),
    "arm_ctc_ffc": dict(PD, computed_torque=ARM_NOMINAL, feed_forward=MOTOR_NOMINAL),
    "arm_ctc_ffc_structured": dict(PD, computed_torque=ARM_NOMINAL, feed_forward=MOTOR_NOMINAL,
                                   motors=MOTOR_ACCURATE, arm=ARM_ACCURATE),
    "arm_ctc_ffc_unstructured": dict(PD, computed_torque=ARM_NOMINAL,
                                     feed_forward=MOTOR_NOMINAL, disturbance=DISTURBANCE),
}


def max_abs(a):
    return float(np.max(np.abs(a)))


@pytest.mark.parametrize("name", list(ARM_CASES))
def test_arm_scenario_matches_scipy_reference(runs, name):
    r = runs(name)
    s = cl.simulate_arm_system(r.time, rtol=1e-7, atol=1e-9, **ARM_CASES[name])
    # Both integrate the same equations at rtol 1e-6 (scenario) / 1e-7 (scipy
    # Radau). Tolerances: 1e-5 rad on the joint angles and 1e-3 rad on the
    # motor angles (= 1e-4 of the 10 rad reference, 1/50 of the smallest error
    # the thesis quotes, 0.03 rad), 1e-3 V, 1e-3 N.m, 1e-6 m. Observed:
    # < 5e-7 rad on qm, < 1e-6 V, < 4e-5 N.m.
    assert max_abs(r["q1"] - s["q1"]) < 1e-5
    assert max_abs(r["q2"] - s["q2"]) < 1e-5
    assert max_abs(r["qm1"] - s["qm1"]) < 1e-3
    assert max_abs(r["qm2"] - s["qm2"]) < 1e-3
    assert max_abs(r["v1"] - s["v1"]) < 1e-3
    assert max_abs(r["v2"] - s["v2"]) < 1e-3
    assert max_abs(r["x_ee"] - s["x_ee"]) < 1e-6
    assert max_abs(r["y_ee"] - s["y_ee"]) < 1e-6
    # The reference's joint torque includes the disturbance (the drive's
    # load); the scenario's tau_k is the arm's own M qdd + h (README).
    td = (r["tau_d1"], r["tau_d2"]) if "tau_d1" in r.signals else (0.0, 0.0)
    assert max_abs(r["tau1"] + td[0] - s["tau1"]) < 1e-3
    assert max_abs(r["tau2"] + td[1] - s["tau2"]) < 1e-3
    if name != "arm_open_loop":
        assert max_abs(r["qm1_ref"] - s["qm1_ref"]) < 1e-9
        assert max_abs(r["u_pd1"] - s["u_pd1"]) < 1e-3


def test_motor_step_matches_reference_ode(runs):
    r = runs("motor_step")
    # 0.5 N.m behind a 50:1 gear = 0.01 N.m on the rotor from t = 0.5 s;
    # max_step keeps scipy from stepping over the switch.
    ref = rm.simulate_motor(MOTOR_NOMINAL, 1.0, r.time,
                            tauL=lambda t: 0.01 if t >= 0.5 else 0.0, max_step=1e-3)
    # rtol 1e-8 on both sides; 1e-4 rad/s and 1e-6 A (1e-5 of the ranges)
    assert max_abs(r["w_m"] - ref["w"]) < 1e-4
    assert max_abs(r["i_a"] - ref["i"]) < 1e-6
    assert max_abs(r["theta_m"] - ref["theta"]) < 1e-4


def test_motor_pd_step_matches_reference(runs):
    r = runs("motor_pd_step")
    ref = cl.simulate_motor_pd_step(MOTOR_NOMINAL, 9.42, 0.0345, r.time, derivative_kick=False)
    # rtol 1e-8: 1e-6 rad on the 1 rad step, 1e-4 V on a 9.4 V peak
    assert max_abs(r["theta_m"] - ref["theta"]) < 1e-6
    assert max_abs(r["v"] - ref["v"]) < 1e-4


SCENARIO_SIGNALS = {
    "motor_step": (("w_m", 1e-4), ("i_a", 1e-6)),
    "motor_pd_step": (("theta_m", 1e-6), ("v", 1e-4)),
    **{n: (("qm1", 1e-3), ("qm2", 1e-3), ("v1", 1e-3), ("v2", 1e-3)) for n in ARM_CASES},
    # open loop: the motor angles run away to 3.5e3 rad in 200 s, so the bound
    # is relative: 3e-6 of the final angle at the scenario's rtol 1e-6
    "arm_open_loop": (("qm1", 1e-2), ("qm2", 1e-2), ("q1", 1e-4), ("q2", 1e-4)),
}


@pytest.mark.parametrize("name", list(SCENARIO_SIGNALS))
def test_me_agrees_with_cs(runs, name):
    # Model exchange (fmpy's CVode) and co-simulation (the FMU's Rosenbrock
    # solver) at the scenario's tolerance: same bounds as against the scipy
    # reference (both are integration errors of the same equations).
    cs, me = runs(name, "cs"), runs(name, "me")
    # fmpy records an ME event time twice (before and after the event: the
    # load step at 0.5 s, the disturbance switch at 5 s); compare on the
    # common grid without those instants.
    dup = me.time[1:][np.diff(me.time) == 0]
    keep_me = ~np.isin(me.time, dup)
    keep_cs = ~np.isin(cs.time, dup)
    assert np.array_equal(cs.time[keep_cs], me.time[keep_me])
    for sig, tol in SCENARIO_SIGNALS[name]:
        assert max_abs(cs[sig][keep_cs] - me[sig][keep_me]) < tol, sig
