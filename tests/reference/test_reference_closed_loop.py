"""Closed-loop reference simulations: analytic limits and internal consistency."""

import numpy as np
import pytest
from scipy import signal

from pyharness.design import design_pd
from pyharness.reference.arm import forward_kinematics, h_vector, inverse_dynamics, mass_matrix
from pyharness.reference.closed_loop import (ARM_SIGNALS, feed_forward_voltage,
                                             simulate_arm_system, simulate_motor_pd,
                                             simulate_motor_pd_step)
from pyharness.reference.params import (ARM_ACCURATE, ARM_NOMINAL, GEAR_RATIOS,
                                        MOTOR_ACCURATE, MOTOR_NOMINAL)
from pyharness.reference.trajectory import PickAndPlace

PD = design_pd(**MOTOR_NOMINAL.as_dict(), damping_ratio=0.95)
REF1 = PickAndPlace(offset=0.0, amplitude=2.0, startTime=0.05, holdTime=0.1,
                    moveTime=0.1, blendTime=0.02)
REF2 = PickAndPlace(offset=0.5, amplitude=-1.0, startTime=0.05, holdTime=0.1,
                    moveTime=0.1, blendTime=0.02)


def _const(value):
    return lambda t: (value, 0.0, 0.0, 0.0)


def _settling_time(t, y, final, band=0.02):
    outside = np.nonzero(np.abs(y - final) > band * abs(final))[0]
    return t[outside[-1] + 1] if outside.size else t[0]


# ------------------------------------------------------------ single motor
def test_pd_step_matches_root_locus_closed_loop():
    t = np.linspace(0.0, 0.08, 8001)
    sim = simulate_motor_pd_step(MOTOR_NOMINAL, PD.Kp, PD.Kd, t)
    num = PD.K * np.polymul([1.0, PD.zero], PD.num)
    den = np.polyadd(PD.den, num)
    _, y = signal.step(signal.lti(num, den), T=t)
    # Same linear system, ODE (rtol 1e-9) vs matrix exponential.
    np.testing.assert_allclose(sim["theta"], y, atol=1e-7)
    # Section 3.1: ts ~ 20 ms (2 % band; 19.3 ms for this design), no
    # visible overshoot (0.019 % here, bound 0.1 %).
    ts = _settling_time(t, sim["theta"], 1.0)
    assert 0.018 < ts < 0.022
    assert sim["theta"].max() < 1.001
    assert sim["theta"][-1] == pytest.approx(1.0, abs=1e-4)


def test_pd_step_without_derivative_kick():
    t = np.linspace(0.0, 0.08, 8001)
    sim = simulate_motor_pd_step(MOTOR_NOMINAL, PD.Kp, PD.Kd, t, derivative_kick=False)
    # Derivative on the measurement only: Kp L / (1 + (Kp + Kd s) L).
    den = np.polyadd(PD.den, np.polymul([PD.Kd, PD.Kp], PD.num))
    _, y = signal.step(signal.lti(PD.Kp * PD.num, den), T=t)
    np.testing.assert_allclose(sim["theta"], y, atol=1e-7)
    # Without the compensator zero the response is slower (poles move) and
    # still essentially free of overshoot (7e-5 here).
    assert sim["theta"].max() < 1.001
    assert _settling_time(t, sim["theta"], 1.0) > 0.022


def test_pd_with_load_steady_error():
    # Constant motor-side load: w = 0, V = R i = R tauL/Km = Kp e.
    t = np.linspace(0.0, 0.15, 151)
    tl = 5e-3
    sim = simulate_motor_pd_step(MOTOR_NOMINAL, PD.Kp, PD.Kd, t, amplitude=0.0, tauL=tl)
    e = -sim["theta"][-1]
    assert e == pytest.approx(MOTOR_NOMINAL.R * tl / (MOTOR_NOMINAL.Km * PD.Kp), rel=1e-6)


def test_feed_forward_cancels_tracking_error():
    t = np.linspace(0.0, 0.5, 1001)
    exact = simulate_motor_pd(MOTOR_NOMINAL, PD.Kp, PD.Kd, REF1, t,
                              feed_forward=MOTOR_NOMINAL)
    # Zero initial error and an exact inverse model: the error obeys the
    # homogeneous closed-loop equation, so only solver error remains
    # (amplitude 2 rad, rtol 1e-9).
    assert np.max(np.abs(exact["theta"] - exact["ref"])) < 1e-6
    pd_only = simulate_motor_pd(MOTOR_NOMINAL, PD.Kp, PD.Kd, REF1, t)
    wrong_ff = simulate_motor_pd(MOTOR_NOMINAL, PD.Kp, PD.Kd, REF1, t,
                                 feed_forward=MOTOR_ACCURATE)
    # Without (or with a wrong) feed-forward the moves leave a visible lag.
    assert np.max(np.abs(pd_only["theta"] - pd_only["ref"])) > 1e-2
    assert np.max(np.abs(wrong_ff["theta"] - wrong_ff["ref"])) > 1e-3
    np.testing.assert_allclose(exact["v"], exact["u_pd"] + exact["v_ff"], rtol=1e-14)


def test_feed_forward_formula():
    p = MOTOR_NOMINAL
    v = feed_forward_voltage(p, 2.0, 3.0, 5.0)
    assert v == pytest.approx((p.L * p.Jm * 5 + (p.L * p.Bm + p.R * p.Jm) * 3
                               + (p.R * p.Bm + p.Kb * p.Km) * 2) / p.Km, rel=1e-14)


# ------------------------------------------------------------- arm system
def test_pd_gravity_steady_state_error():
    # Constant references: at rest, Km i = h_k / r_k and V = R i = Kp e, so
    # e_k = R h_k(q) / (r_k Km Kp). Thesis Fig. 3.5: ~0.5 rad and ~0.03 rad.
    t = np.linspace(0.0, 1.5, 16)
    out = simulate_arm_system(t, Kp=PD.Kp, Kd=PD.Kd, references=(_const(0.0), _const(0.0)))
    q = np.array([out["q1"][-1], out["q2"][-1]])
    h = h_vector(q, [0.0, 0.0], ARM_NOMINAL)
    r = np.array(GEAR_RATIOS)
    e_expected = MOTOR_NOMINAL.R * h / (r * MOTOR_NOMINAL.Km * PD.Kp)
    e = np.array([out["qm1_ref"][-1] - out["qm1"][-1], out["qm2_ref"][-1] - out["qm2"][-1]])
    # The loaded loop is lightly damped; after 1.5 s the residual ringing
    # is below 0.1 % of the offset.
    np.testing.assert_allclose(e, e_expected, rtol=1e-3)
    assert e[0] == pytest.approx(0.47, abs=0.01)
    assert e[1] == pytest.approx(0.0246, abs=0.001)


def test_computed_torque_and_feed_forward_exact_tracking():
    t = np.linspace(0.0, 0.45, 451)
    out = simulate_arm_system(t, Kp=PD.Kp, Kd=PD.Kd, references=(REF1, REF2),
                              computed_torque=ARM_NOMINAL, feed_forward=MOTOR_NOMINAL)
    # Exact estimate and inverse motor model, consistent initial state: the
    # motor-angle errors stay at solver level (rtol 1e-8 on ~2 rad).
    for k in (1, 2):
        assert np.max(np.abs(out[f"qm{k}"] - out[f"qm{k}_ref"])) < 1e-6
    # Without feed-forward only the moves ("vertical parts") show an error;
    # the holds ("horizontal parts") recover it.
    ct = simulate_arm_system(t, Kp=PD.Kp, Kd=PD.Kd, references=(REF1, REF2),
                             computed_torque=ARM_NOMINAL)
    m = REF1.phases(t)
    err = np.abs(ct["qm1"] - ct["qm1_ref"])
    assert err[m["move"]].max() > 0.05
    late_hold = m["hold"] & (REF1.phases(t - 0.08)["hold"])   # 80 ms into a hold
    assert err[late_hold].max() < 1e-3


def test_disturbance_steady_state_error():
    t = np.linspace(0.0, 1.2, 13)
    t0, tau_d = 0.05, (2.5, 2.0)
    out = simulate_arm_system(t, Kp=PD.Kp, Kd=PD.Kd, references=(_const(0.0), _const(0.0)),
                              computed_torque=ARM_NOMINAL, feed_forward=MOTOR_NOMINAL,
                              disturbance={"start_time": t0, "tau": tau_d})
    assert out["qm1"][0] == 0.0 and out["tau_d1"][0] == 0.0
    # Computed torque cancels h exactly, leaving only the disturbance:
    # e_k = R tau_d_k / (r_k Km Kp).
    r = np.array(GEAR_RATIOS)
    e_expected = MOTOR_NOMINAL.R * np.array(tau_d) / (r * MOTOR_NOMINAL.Km * PD.Kp)
    e = -np.array([out["qm1"][-1], out["qm2"][-1]])
    np.testing.assert_allclose(e, e_expected, rtol=1e-3)
    np.testing.assert_allclose([out["tau_d1"][-1], out["tau_d2"][-1]], tau_d)


def test_structured_uncertainty_internal_consistency():
    # Accurate plant, nominal estimate and feed-forward (section 3.2): the
    # implicit computed-torque term makes the rotor equations a coupled
    # 2x2 system in qdd. Check the returned signals satisfy every equation.
    t = np.linspace(0.0, 0.3, 3001)
    out = simulate_arm_system(t, motors=MOTOR_ACCURATE, arm=ARM_ACCURATE, Kp=PD.Kp,
                              Kd=PD.Kd, references=(REF1, REF2),
                              computed_torque=ARM_NOMINAL, feed_forward=MOTOR_NOMINAL)
    assert set(ARM_SIGNALS) | {"t"} == set(out)
    q = np.array([out["q1"], out["q2"]])
    qd = np.array([out["qd1"], out["qd2"]])
    qdd = np.array([out["qdd1"], out["qdd2"]])
    r = np.array(GEAR_RATIOS)[:, None]
    tau = inverse_dynamics(q, qd, qdd, ARM_ACCURATE)
    np.testing.assert_allclose(np.array([out["tau1"], out["tau2"]]), tau, rtol=1e-12, atol=1e-12)
    D_hat = mass_matrix(q, ARM_NOMINAL)
    tau_ct = (np.einsum("ijn,jn->in", D_hat, qdd) + h_vector(q, qd, ARM_NOMINAL)) / r
    np.testing.assert_allclose(np.array([out["tau_ct1"], out["tau_ct2"]]), tau_ct,
                               rtol=1e-12, atol=1e-12)
    p = MOTOR_ACCURATE
    i = np.array([out["i1"], out["i2"]])
    wm = np.array([out["wm1"], out["wm2"]])
    lhs = p.Jm * r * qdd + p.Bm * wm
    rhs = p.Km * i - tau / r + tau_ct
    # Algebraic identity up to round-off relative to the torque scale.
    np.testing.assert_allclose(lhs, rhs, atol=1e-12 * np.abs(p.Km * i).max() + 1e-15)
    # Returned qdd is the time derivative of qd (central differences on a
    # 0.1 ms grid; loose bound because of the fast electrical transients).
    fd = np.gradient(qd, t, axis=1)
    np.testing.assert_allclose(fd[:, 5:-5], qdd[:, 5:-5], atol=1e-2 * np.abs(qdd).max())
    np.testing.assert_allclose(np.array([out["qm1"], out["qm2"]]), r * q, rtol=1e-14)
    # The structured uncertainty leaves a clear tracking error (Fig. 3.14).
    assert np.max(np.abs(out["qm1"] - out["qm1_ref"])) > 0.05


def test_open_loop_one_volt():
    t = np.linspace(0.0, 0.5, 51)
    out = simulate_arm_system(t, control="open_loop", open_loop_voltage=1.0)
    np.testing.assert_array_equal(out["v1"], 1.0)
    np.testing.assert_array_equal(out["u_pd1"], 0.0)
    assert np.all(np.isnan(out["qm1_ref"]))
    # Section 2.6: gravity on the shoulder (5.2 N m / 90 > motor torque)
    # drives q1 negative; the elbow turns slowly positive.
    assert np.all(np.diff(out["q1"][1:]) < 0) and out["q1"][-1] < -0.3
    assert 0 < out["q2"][-1] < 0.2
    x, y = forward_kinematics(np.array([out["q1"], out["q2"]]), ARM_NOMINAL)
    np.testing.assert_allclose(out["x_ee"], x, rtol=1e-14)
    np.testing.assert_allclose(out["y_ee"], y, rtol=1e-14)


def test_arm_system_argument_errors():
    t = np.linspace(0, 0.01, 3)
    with pytest.raises(ValueError, match="control"):
        simulate_arm_system(t, control="fel")
    with pytest.raises(ValueError, match="Kp"):
        simulate_arm_system(t, references=(REF1, REF2))
    with pytest.raises(ValueError, match="references"):
        simulate_arm_system(t, Kp=1.0, Kd=0.1)
