"""Arm2DOF (eqs 2.28-2.29) against ``pyharness.reference.arm``.

``pyharness.reference.arm`` is written separately in NumPy and is itself
checked against the Robotics Toolbox's ``rne`` and a sympy Lagrangian
(tests/reference). Here the exported arm is integrated under prescribed
joint torques and compared with a scipy integration of the reference's
forward dynamics.
"""

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from pyharness.reference import arm as ra
from pyharness.reference.params import ARM_NOMINAL

from components_helpers import max_abs

DRIVEN = "ArmTracking_Examples_ArmTorqueDriven"
FREE = "ArmTracking_Examples_ArmFreeSwing"
SIG = ("q1", "q2", "qd1", "qd2", "tau1", "tau2", "x_ee", "y_ee")


def applied(t):
    # The bench's defaults: T1 = 2, T2 = 0.3, A1 = 1.5, A2 = 0.4, w1 = 3, w2 = 5.
    return np.array([2.0 + 1.5 * np.sin(3.0 * t), 0.3 + 0.4 * np.sin(5.0 * t)])


def reference_motion(t, friction=None):
    b = friction or {}

    def rhs(tt, x):
        tau = applied(tt)
        qd = x[2:]
        tau_f = np.array([b.get("b1", 0.0) * qd[0] + b.get("tauC1", 0.0) * np.tanh(qd[0] / 0.01),
                          b.get("b2", 0.0) * qd[1] + b.get("tauC2", 0.0) * np.tanh(qd[1] / 0.01)])
        return [qd[0], qd[1], *ra.forward_dynamics(x[:2], qd, tau - tau_f, ARM_NOMINAL)]

    # explicit DOP853 for the smooth frictionless arm; the tanh Coulomb term
    # (slope tauC/w_c) makes the friction case stiff, hence Radau there.
    method = "Radau" if b else "DOP853"
    sol = solve_ivp(rhs, (t[0], t[-1]), [0.0, 0.0, 0.0, 0.0], t_eval=t, method=method,
                    rtol=1e-10 if b else 1e-12, atol=1e-12)
    assert sol.success
    return sol.y


@pytest.mark.parametrize("fmi_type, tol", [("CoSimulation", 1e-6), ("ModelExchange", 2e-5)])
def test_torque_driven_arm_matches_reference(sim, fmi_type, tol):
    # The arm starts horizontal, the torques stay below gravity, so it falls
    # and swings several radians in 3 s (every Coriolis/centrifugal term
    # matters). Tolerance: the FMU runs at rtol 1e-8 and the motion is not
    # chaotic over 3 s, so 1e-6 rad (CS) / 2e-5 rad (fmpy's CVode, ME) bound
    # the integration error; an error in any term of M or h (e.g. I2 = 0.98
    # instead of 0.098, or a missing factor 1/2) moves q by > 0.1 rad.
    r = sim(DRIVEN, SIG, fmi_type=fmi_type)
    t = r["time"]
    q1, q2, qd1, qd2 = reference_motion(t)
    assert max_abs(q1) > 1.0 and max_abs(q2) > 1.0  # the motion is large
    assert max_abs(r["q1"] - q1) < tol
    assert max_abs(r["q2"] - q2) < tol
    assert max_abs(r["qd1"] - qd1) < 20 * tol
    assert max_abs(r["qd2"] - qd2) < 20 * tol
    # the arm's joint torques (M qdd + h) equal the applied torques (exact)
    tau = applied(t)
    assert max_abs(r["tau1"] - tau[0]) < 1e-9
    assert max_abs(r["tau2"] - tau[1]) < 1e-9
    # forward kinematics (section 2.2.1) of the recorded angles
    x, y = ra.forward_kinematics(np.vstack([r["q1"], r["q2"]]))
    assert max_abs(r["x_ee"] - x) < 1e-12
    assert max_abs(r["y_ee"] - y) < 1e-12


def test_joint_friction_matches_reference(sim):
    # Optional viscous and smooth Coulomb friction (tau_f = b qd + tauC
    # tanh(qd/w_c), w_c = 0.01 rad/s) subtracted from the applied torque in the
    # reference. Same tolerance as above; without friction the motion differs
    # by more than 0.05 rad, checked below so the test discriminates.
    fr = {"b1": 0.3, "b2": 0.1, "tauC1": 0.2, "tauC2": 0.05}
    r = sim(DRIVEN, SIG, start_values={f"arm.{k}": v for k, v in fr.items()})
    t = r["time"]
    q1, q2, _, _ = reference_motion(t, fr)
    assert max_abs(r["q1"] - q1) < 1e-5
    assert max_abs(r["q2"] - q2) < 1e-5
    q1_free, _, _, _ = reference_motion(t)
    assert max_abs(r["q1"] - q1_free) > 0.05


def test_free_swing_conserves_energy_and_matches_reference(sim):
    r = sim(FREE, ("q1", "q2", "energy"))
    t = r["time"]

    def rhs(tt, x):
        return [x[2], x[3], *ra.forward_dynamics(x[:2], x[2:], [0.0, 0.0], ARM_NOMINAL)]

    sol = solve_ivp(rhs, (0, t[-1]), [0, 0, 0, 0], t_eval=t, method="DOP853", rtol=1e-12,
                    atol=1e-12)
    # Released horizontal without torque the double pendulum swings for 5 s;
    # 1e-5 rad at rtol 1e-8 (the motion is mildly sensitive to initial errors).
    assert max_abs(r["q1"] - sol.y[0]) < 1e-5
    assert max_abs(r["q2"] - sol.y[1]) < 1e-5
    # energy (K + m g y, eqs 2.19/2.25) from the reference, starting at 0 (horizontal)
    e_ref = ra.energy(sol.y[:2], sol.y[2:], ARM_NOMINAL)
    e_ref = e_ref if np.ndim(e_ref) == 1 else np.sum(e_ref, axis=0)
    assert max_abs(r["energy"] - e_ref) < 1e-5
    # Conservation: the energy swings between kinetic and potential (about 2 J
    # each way) while the total stays at 0 within the integrator's error.
    assert max_abs(r["energy"]) < 1e-5
