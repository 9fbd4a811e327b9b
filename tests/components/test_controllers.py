"""PD, feed-forward and computed-torque blocks, each alone on its own bench."""

import numpy as np
import pytest

from pyharness.reference import arm as ra
from pyharness.reference.closed_loop import feed_forward_voltage
from pyharness.reference.params import (ARM_ACCURATE, ARM_NOMINAL, MOTOR_ACCURATE,
                                        MOTOR_NOMINAL)
from pyharness.reference.trajectory import PickAndPlace

from components_helpers import max_abs


def test_pd_block(sim):
    # u = Kp (ref - theta) + Kd (dref - w) with the thesis's gains 9.42, 0.0345,
    # inputs re-computed here from the bench's formulas; a static block, so
    # the difference is round-off only.
    r = sim("ArmTracking_Examples_PDAlone", ("u",))
    t = r["time"]
    u = 9.42 * (2 * np.sin(3 * t) - t) + 0.0345 * (6 * np.cos(3 * t) - 1 - 0.5 * np.cos(t))
    assert max_abs(r["u"] - u) < 1e-12 * max_abs(u)


@pytest.mark.parametrize("motor, label", [(MOTOR_NOMINAL, "nominal"),
                                          (MOTOR_ACCURATE, "accurate")])
def test_feed_forward_fed_with_reference(sim, motor, label):
    sv = {"ff.R": motor.R, "ff.L": motor.L, "ff.Kb": motor.Kb, "ff.Km": motor.Km,
          "ff.Jm": motor.Jm, "ff.Bm": motor.Bm}
    r = sim("ArmTracking_Examples_FeedForwardReference", ("y", "u_ff"), start_values=sv)
    t = r["time"]
    ref = np.array([PickAndPlace(0.0, 10.0, 0.0, 1.0, 1.5, 0.3)(tk) for tk in t]).T
    u = feed_forward_voltage(motor, ref[1], ref[2], ref[3])
    # inverse of eq. 2.30 evaluated on the same closed-form derivatives:
    # round-off only (1e-9 of the peak voltage, 0.45 V nominal / 1.1 V accurate)
    assert max_abs(r["u_ff"] - u) < 1e-9 * max_abs(u)


@pytest.mark.parametrize("arm", [ARM_NOMINAL, ARM_ACCURATE], ids=["nominal", "accurate"])
def test_computed_torque_is_inverse_dynamics_over_r(sim, arm):
    # eq 3.9: tau_k = (D(theta) thetadd + h(theta, thetad))_k / r_k, with the
    # block's der() of its inputs: the exporter differentiates the prescribed
    # angles theta_k = c_k + A_k sin(w_k t) twice. Reference: the NumPy inverse
    # dynamics with the analytic derivatives.
    sv = {f"ctc.{k}": getattr(arm, k) for k in ("a1", "a2", "m1", "m2", "I1", "I2", "g")}
    r = sim("ArmTracking_Examples_ComputedTorqueBench", ("theta1", "theta2", "tau1", "tau2"),
            start_values=sv)
    t = r["time"]
    q = np.array([-0.3 + 0.8 * np.sin(2 * t), 0.5 + 0.6 * np.sin(3 * t)])
    qd = np.array([1.6 * np.cos(2 * t), 1.8 * np.cos(3 * t)])
    qdd = np.array([-3.2 * np.sin(2 * t), -5.4 * np.sin(3 * t)])
    assert max_abs(r["theta1"] - q[0]) < 1e-12
    tau = np.array([ra.inverse_dynamics(q[:, k], qd[:, k], qdd[:, k], arm)
                    for k in range(len(t))]).T
    # closed-form on both sides: round-off only (1e-9 of the peak torque)
    assert max_abs(r["tau1"] - tau[0] / 90.0) < 1e-9 * max_abs(tau[0] / 90.0)
    assert max_abs(r["tau2"] - tau[1] / 220.0) < 1e-9 * max_abs(tau[1] / 220.0)
    # inertial and velocity terms matter here, not just gravity
    grav = np.array([ra.inverse_dynamics(q[:, k], [0, 0], [0, 0], arm) for k in range(len(t))]).T
    assert max_abs(tau[0] - grav[0]) > 0.2 * max_abs(tau[0])
