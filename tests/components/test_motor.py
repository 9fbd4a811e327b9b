"""DCMotor (section 2.5, Appendix A) and IdealGear against independent computations.

References: the no-load transfer functions of eq. A.9 (scipy.signal step
responses of ``pyharness.reference.motor.transfer_function``), the scipy ODE
of ``pyharness.reference.motor`` and the closed-form steady state.
"""

import numpy as np
import pytest

from pyharness.reference import motor as rm
from pyharness.reference.params import MOTOR_NOMINAL

from components_helpers import max_abs, model_description

NOLOAD = "ArmTracking_Examples_MotorNoLoad"
GEARED = "ArmTracking_Examples_GearedInertia"
SIGNALS = ("theta_m", "w_m", "i_a", "tau_m")


@pytest.fixture(scope="module")
def noload(sim):
    return sim(NOLOAD, SIGNALS)


@pytest.mark.parametrize("fmi_signal, output, scale", [
    ("theta_m", "theta", 18.37 * 0.5), ("w_m", "w", 18.37), ("i_a", "i", 0.3)])
def test_motor_matches_transfer_function(noload, fmi_signal, output, scale):
    # theta/V, w/V, i/V of eq. A.9 stepped with scipy.signal (an LTI solution
    # computed by matrix exponentials, independent of any ODE solver). The FMU
    # runs at rtol 1e-8, so 1e-6 of each signal's range (18.4 rad/s, 9.2 rad
    # at 0.5 s, 0.3 A peak current) is well above its integration error and
    # far below any parameter error (a 1 % change of Bm moves w by 0.1 rad/s).
    t = noload["time"]
    ref = rm.transfer_function_step_response(MOTOR_NOMINAL, t, V=1.0, output=output)
    assert max_abs(noload[fmi_signal] - ref) < 1e-6 * scale


def test_motor_matches_reference_ode_and_steady_state(noload):
    t = noload["time"]
    ref = rm.simulate_motor(MOTOR_NOMINAL, 1.0, t)
    # Same tolerance reasoning as above (both integrators at rtol <= 1e-8).
    assert max_abs(noload["w_m"] - ref["w"]) < 2e-5
    assert max_abs(noload["i_a"] - ref["i"]) < 1e-6
    # tau_m = Km i exactly (a definition, so round-off only)
    assert max_abs(noload["tau_m"] - MOTOR_NOMINAL.Km * noload["i_a"]) < 1e-12
    # Closed-form steady state w = Km V/(R Bm + Kb Km) = 18.367 rad/s, i = Bm w/Km = 0.0391 A;
    # at t = 0.5 s the mechanical mode (time constant 4.2 ms) has decayed by e^-120.
    w_ss, i_ss = rm.no_load_steady_state(MOTOR_NOMINAL, 1.0)
    assert noload["w_m"][-1] == pytest.approx(w_ss, rel=1e-6)
    assert noload["i_a"][-1] == pytest.approx(i_ss, rel=1e-5)


def test_motor_me_agrees_with_cs(sim, noload):
    me = sim(NOLOAD, SIGNALS, fmi_type="ModelExchange")
    # fmpy's CVode (ME) and the FMU's own Rosenbrock solver (CS), both at
    # rtol 1e-8: they agree to far better than 1e-5 of the signal ranges.
    assert max_abs(me["w_m"] - noload["w_m"]) < 1e-4
    assert max_abs(me["i_a"] - noload["i_a"]) < 1e-5


# ------------------------------------------------------------------ gear

@pytest.fixture(scope="module")
def geared(sim):
    return sim(GEARED, ("w_m", "w_load", "i_a"))


def test_gear_reflects_load_inertia_as_J_over_r_squared(geared):
    # A rigid 50:1 gear with a 0.1 kg.m2 load: the motor sees Jm + J/r^2 =
    # 3.3e-6 + 4e-5 kg.m2 (13 times the rotor alone), so the no-load
    # transfer function with the effective inertia must match.
    from dataclasses import replace
    eff = replace(MOTOR_NOMINAL, Jm=MOTOR_NOMINAL.Jm + 0.1 / 50 ** 2)
    t = geared["time"]
    w_ref = rm.transfer_function_step_response(eff, t, output="w")
    assert max_abs(geared["w_m"] - w_ref) < 1e-5 * 18.37
    i_ref = rm.transfer_function_step_response(eff, t, output="i")
    assert max_abs(geared["i_a"] - i_ref) < 1e-6
    # The rotor alone would settle 13 times faster: the test discriminates.
    w_rotor_only = rm.transfer_function_step_response(MOTOR_NOMINAL, t, output="w")
    assert max_abs(geared["w_m"] - w_rotor_only) > 1.0
    # motor angle = r x load angle, hence w_load = w_m / r (exact constraint)
    assert max_abs(geared["w_load"] - geared["w_m"] / 50) < 1e-12


def test_gear_removes_the_dependent_states():
    # Motor (theta_m, w_m, i_a) + load inertia (phi, w) rigidly coupled by
    # the gear: the exporter must keep one angle and one speed (2 mechanical
    # states) plus the current, i.e. 3 continuous states, not 5.
    md = model_description(GEARED)
    derivs = md.find("ModelStructure").find("Derivatives").findall("Unknown")
    variables = list(md.find("ModelVariables"))
    states = [variables[int(variables[int(u.get("index")) - 1].find("Real").get("derivative")) - 1]
              .get("name") for u in derivs]
    assert len(states) == 3, states
    mechanical = [s for s in states if "i_a" not in s]
    assert len(mechanical) == 2, states
