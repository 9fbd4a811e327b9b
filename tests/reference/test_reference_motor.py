"""DC motor reference: closed forms, transfer functions and the ODE agree."""

import numpy as np
import pytest

from pyharness.design import motor_transfer_function
from pyharness.reference.motor import (motor_jacobian, motor_rhs, no_load_steady_state,
                                       simulate_motor, steady_state, transfer_function,
                                       transfer_function_step_response)
from pyharness.reference.params import MOTOR_ACCURATE, MOTOR_NOMINAL


def test_no_load_speed_section_2_6():
    w, i = no_load_steady_state(MOTOR_NOMINAL, 1.0)
    # Km V / (R Bm + Km^2) = 0.047 / 0.002559 = 18.3665 rad/s.
    assert w == pytest.approx(0.047 / (3.5 * 1e-4 + 0.047 ** 2), rel=1e-14)
    assert w == pytest.approx(18.37, abs=5e-3)
    # Thesis: "about 0.04 A"; exact Bm w / Km = 0.03908 A.
    assert i == pytest.approx(0.0391, abs=5e-5)


def test_loaded_steady_state_matches_fig_2_10_2_11():
    # Section 2.6 reports 4.7 rad/s and 0.22 A after the load is applied;
    # this corresponds to a motor-side load of about 0.01 N m.
    w, i = steady_state(MOTOR_NOMINAL, 1.0, 0.01)
    assert w == pytest.approx(4.7, abs=0.05)
    assert i == pytest.approx(0.22, abs=5e-3)


@pytest.mark.parametrize("params", [MOTOR_NOMINAL, MOTOR_ACCURATE])
def test_simulation_reaches_steady_state(params):
    t = np.linspace(0.0, 0.3, 301)
    tl = 2e-3
    r = simulate_motor(params, 1.0, t, tauL=tl)
    w, i = steady_state(params, 1.0, tl)
    # Slowest pole is about -240 1/s (nominal): exp(-240*0.3) ~ 1e-31, so the
    # remaining error is integrator tolerance only (rtol 1e-10).
    assert r["w"][-1] == pytest.approx(w, rel=1e-7)
    assert r["i"][-1] == pytest.approx(i, rel=1e-7)
    assert r["tau_m"][-1] == pytest.approx(params.Km * i, rel=1e-7)


@pytest.mark.parametrize("output,key", [("theta", "theta"), ("w", "w"), ("i", "i")])
def test_ode_step_matches_transfer_function(output, key):
    t = np.linspace(0.0, 0.05, 2001)
    sim = simulate_motor(MOTOR_NOMINAL, 1.0, t)
    tf = transfer_function_step_response(MOTOR_NOMINAL, t, V=1.0, output=output)
    scale = np.max(np.abs(tf))
    # Both are exact for a constant input up to solver tolerance
    # (rtol 1e-10, atol 1e-12) and expm round-off: 1e-7 of the signal range.
    np.testing.assert_allclose(sim[key], tf, atol=1e-7 * scale, rtol=0)


def test_transfer_function_matches_design_module():
    # Independent constructions: polynomial products here, expanded
    # coefficients in pyharness.design.
    for p in (MOTOR_NOMINAL, MOTOR_ACCURATE):
        num, den = transfer_function(p, "theta")
        num2, den2 = motor_transfer_function(**p.as_dict())
        np.testing.assert_allclose(num, num2, rtol=1e-14)
        np.testing.assert_allclose(den, den2, rtol=1e-12, atol=0)


def test_transfer_function_bad_output():
    with pytest.raises(ValueError, match="output"):
        transfer_function(MOTOR_NOMINAL, "torque")


def test_rhs_linear_and_jacobian():
    rng = np.random.default_rng(1)
    J = motor_jacobian(MOTOR_NOMINAL)
    f0 = np.array(motor_rhs(0.0, [0.0, 0.0, 0.0], MOTOR_NOMINAL, 0.0, 0.0))
    assert np.all(f0 == 0.0)
    for _ in range(5):
        x = rng.normal(size=3)
        f = np.array(motor_rhs(0.0, x, MOTOR_NOMINAL, 0.0, 0.0))
        np.testing.assert_allclose(f, J @ x, rtol=1e-12, atol=1e-9)
    # Input terms: V enters the current equation, tauL the speed equation.
    fv = np.array(motor_rhs(0.0, [0, 0, 0], MOTOR_NOMINAL, 2.0, 0.0))
    ft = np.array(motor_rhs(0.0, [0, 0, 0], MOTOR_NOMINAL, 0.0, 1e-3))
    np.testing.assert_allclose(fv, [2.0 / MOTOR_NOMINAL.L, 0, 0], rtol=1e-14)
    np.testing.assert_allclose(ft, [0, -1e-3 / MOTOR_NOMINAL.Jm, 0], rtol=1e-14)


def test_rhs_accepts_callables():
    f = motor_rhs(0.2, [0.1, 2.0, 0.0], MOTOR_NOMINAL, lambda t: 5 * t, lambda t: t * 1e-3)
    g = motor_rhs(0.2, [0.1, 2.0, 0.0], MOTOR_NOMINAL, 1.0, 2e-4)
    assert f == pytest.approx(g, rel=1e-14)


def test_load_step_transient():
    # Load applied at 0.5 s as in section 2.6 (motor-side value 0.01 N m).
    t = np.linspace(0.0, 0.8, 8001)
    r = simulate_motor(MOTOR_NOMINAL, 1.0, t, tauL=lambda tt: 0.01 if tt >= 0.5 else 0.0,
                       max_step=1e-3)
    w0, _ = no_load_steady_state(MOTOR_NOMINAL, 1.0)
    w1, i1 = steady_state(MOTOR_NOMINAL, 1.0, 0.01)
    assert r["w"][t.searchsorted(0.49)] == pytest.approx(w0, rel=1e-6)
    assert r["w"][-1] == pytest.approx(w1, rel=1e-6)
    assert r["i"][-1] == pytest.approx(i1, rel=1e-6)
    # Angle is the integral of speed. Trapezoid error on the 0.1 ms grid is
    # dominated by the first millisecond (w'' ~ 1e5 rad/s^3): ~1e-6 rad.
    theta_int = np.concatenate([[0.0], np.cumsum(0.5 * (r["w"][1:] + r["w"][:-1]) * np.diff(t))])
    np.testing.assert_allclose(r["theta"], theta_int, atol=1e-5)
