"""Every scenario's key numbers against the thesis (sections 2.6, 3.1, 3.2).

Each thesis comparison states its tolerance and why. Where our number is
outside the thesis's rounding interval, the assertion next to it checks our
number against an independent closed-form value (static balance of the PD
loop, velocity constant), which locates the difference: the thesis's numbers
are read off its figures and some depend on data it does not give (gear ratio
of the motor test, the pick-and-place trajectory).

Static balance used below: in a hold the PD voltage Kp e balances the load
torque tau_load/r seen by the rotor: Kp e = R tau_load/(r Km) (w = 0), so
e = tau_load R / (r Kp Km). Velocity constant of the PD loop on the
unloaded motor: Kv = Kp Km/(R Bm + Kb Km) = 173 1/s, cruise lag = v/Kv.
"""

import math

import numpy as np
import pytest

from pyharness.reference import arm as ra
from pyharness.reference.params import ARM_ACCURATE, ARM_NOMINAL, MOTOR_ACCURATE, MOTOR_NOMINAL
from pyharness.thesis_table import at, hold_move_errors, settling_time

KP, KD = 9.42, 0.0345
CRUISE = 10.0 / (1.5 - 0.3)  # our pick-and-place cruise speed, rad/s (motor side)


def static_error(tau_joint, r, motor=MOTOR_NOMINAL):
    return tau_joint * motor.R / (r * KP * motor.Km)


def gravity(arm):
    return ra.inverse_dynamics([0.0, 0.0], [0.0, 0.0], [0.0, 0.0], arm)


# ------------------------------------------------------------------ motor_step

def test_motor_step(runs):
    r = runs("motor_step")
    # Thesis: "about 18.3 rad/s", printed to 0.1 rad/s -> +/- 0.1 rad/s (the
    # exact steady state of the thesis's parameters is 18.37).
    assert at(r, "w_m", 0.45) == pytest.approx(18.3, abs=0.1)
    # "about 0.04 A", one significant digit -> rounding interval +/- 0.005 A.
    assert at(r, "i_a", 0.45) == pytest.approx(0.04, abs=0.005)
    # Loaded: 4.7 rad/s and 0.22 A, printed to the last digit shown -> +/- 0.05
    # rad/s and +/- 0.005 A. The gear ratio is not in the thesis; 50:1 is our
    # choice, and it is one free number fitting two thesis values at once.
    assert at(r, "w_m", 1.0) == pytest.approx(4.7, abs=0.05)
    assert at(r, "i_a", 1.0) == pytest.approx(0.22, abs=0.005)
    # Torque: the thesis writes "from about 0.001 N.m to about 0.01 N.m"
    # (figure 2.12) and later "about 0.002 N.m" for the no-load torque; ours
    # is Km i = 0.0018: inside [0.001, 0.0025]. Loaded "about 0.01" (one
    # digit): +/- 0.0015 N.m covers reading a plot at that scale.
    assert 0.001 <= at(r, "tau_m", 0.45) <= 0.0025
    assert at(r, "tau_m", 1.0) == pytest.approx(0.01, abs=0.0015)


# ------------------------------------------------------------------ motor_pd_step

def test_motor_pd_step_settling_with_measured_speed_derivative(runs):
    # The scenario's ideal step has dref = 0, so the derivative acts on the
    # measured speed only: theta/ref = Kp G/(1 + (Kp + Kd s) G). Its poles are
    # the designed -200 +/- 65.7j (and -2323), but the PD zero (s + 273) is
    # not in the numerator, so the response is slower than the root-locus
    # design assumes: 25.4 ms instead of the thesis's ~20 ms. This is a
    # property of the loop, checked against the closed form below.
    r = runs("motor_pd_step")
    ts = settling_time(r.time, r["theta_m"])
    from pyharness.reference.closed_loop import simulate_motor_pd_step
    t = np.linspace(0.0, 0.1, 20001)
    ref = simulate_motor_pd_step(MOTOR_NOMINAL, KP, KD, t, derivative_kick=False)
    # The recording has 0.1 ms samples and the crossing is interpolated:
    # 0.2 ms covers sampling and solver error.
    assert ts == pytest.approx(settling_time(t, ref["theta"]), abs=2e-4)
    assert 0.024 < ts < 0.027
    # no overshoot: below the thesis's specification PO = 0.0001 (0.01 %)
    assert np.max(r["theta_m"]) - 1.0 < 1e-4


def test_motor_pd_step_settling_with_error_derivative(runs):
    # With a 0.1 ms smooth rise the reference derivative is a narrow pulse of
    # area 1 rad, i.e. the PD acts on the whole error (unity-feedback K(s+a)G
    # of the root-locus design, which is what a Dymola PD block on the error
    # does). The thesis's "ts ~ 0.02 s" is a reading of figure 3.3: +/- 1 ms.
    r = runs("motor_pd_step", ref_riseTime=1e-4)
    ts = settling_time(r.time, r["theta_m"])
    assert ts == pytest.approx(0.020, abs=1e-3)
    from pyharness.reference.closed_loop import simulate_motor_pd_step
    t = np.linspace(0.0, 0.1, 20001)
    ref = simulate_motor_pd_step(MOTOR_NOMINAL, KP, KD, t, derivative_kick=True)
    # The ideal impulse (reference) versus a 0.1 ms quintic rise (FMU) shifts
    # the response by about half the rise time: 0.3 ms.
    assert ts == pytest.approx(settling_time(t, ref["theta"]), abs=3e-4)
    # "no overshoot": the thesis's figure 3.3 cannot show less than ~0.5 %;
    # our design's dominant pair has zeta = 0.95 (PO 0.007 %) and the zero adds
    # some: still below 0.5 %.
    assert np.max(r["theta_m"]) - 1.0 < 5e-3


# ------------------------------------------------------------------ arm_open_loop

def test_arm_open_loop(runs):
    r = runs("arm_open_loop")
    # tau1 = 5.2, tau2 = 0.68 N.m at t = 0.5 s, printed to 2 significant
    # digits: +/- 0.05 and +/- 0.005 N.m (rounding intervals).
    assert at(r, "tau1", 0.5) == pytest.approx(5.2, abs=0.05)
    assert at(r, "tau2", 0.5) == pytest.approx(0.68, abs=0.005)
    q1 = np.degrees(r["q1"])
    t = r.time
    k = int(np.argmax(np.diff(q1) > 0))   # first minimum
    # -83.52 deg is printed with 0.01 deg resolution; ours is -83.531: 0.02 deg
    # covers the thesis's rounding and its solver.
    assert q1[k] == pytest.approx(-83.52, abs=0.02)
    # "at t = 22 sec": the bottom is flat -- q1 stays within the thesis's 0.01 deg
    # resolution of the minimum from 21.9 s to 23.4 s -- so the time of the
    # minimum is defined only to about a second; 22 s must lie in that window.
    flat = t[(t < 40) & (q1 <= q1[k] + 0.01)]
    assert flat.min() - 0.5 <= 22.0 <= flat.max() + 0.5
    # then swinging between -66.2 and -83.52 deg (printed resolution 0.1 and
    # 0.01 deg; tolerances 0.05 and 0.02 deg) until 200 s
    after = t >= t[k]
    assert q1[after].max() == pytest.approx(-66.2, abs=0.05)
    assert q1[after].min() == pytest.approx(-83.52, abs=0.02)
    assert t[-1] == pytest.approx(200.0)


# ------------------------------------------------------------------ arm_pd

def test_arm_pd(runs):
    r = runs("arm_pd")
    (h1, m1), (h2, m2) = hold_move_errors(r, 1), hold_move_errors(r, 2)
    g = gravity(ARM_NOMINAL)
    # Our hold errors are the static balance against gravity at q = 0 (the
    # holds are at q1 = 0 and 0.11 rad: cos differs by 0.6 %): 1 % tolerance.
    assert h1 == pytest.approx(static_error(g[0], 90), rel=0.01)
    assert h2 == pytest.approx(static_error(g[1], 220), rel=0.01)
    # Thesis: "about 0.5 rad" and "about 0.03 rad", one significant digit read
    # off figure 3.5 (y axis ~10 rad). Ours 0.469 and 0.0245: the shoulder is
    # inside the rounding interval; the elbow's exact static value 0.0246 would
    # round to 0.02, so the thesis's 0.03 is a reading of the plot (at
    # 0.005 rad, 0.05 % of its axis). Tolerance: 25 % for numbers read off a
    # figure to one digit; the exact checks above hold ours to 1 %.
    assert h1 == pytest.approx(0.5, rel=0.25)
    assert h2 == pytest.approx(0.03, rel=0.25)
    # Moves add the cruise lag v/Kv = 0.048 rad (see arm_ctc); the thesis quotes
    # one number per motor (the hold parts dominate the shoulder's error).
    kv = KP * MOTOR_NOMINAL.Km / (MOTOR_NOMINAL.R * MOTOR_NOMINAL.Bm + MOTOR_NOMINAL.Kb *
                                  MOTOR_NOMINAL.Km)
    assert m2 == pytest.approx(h2 + CRUISE / kv, rel=0.05)
    assert m1 == pytest.approx(0.5, rel=0.25)


# ------------------------------------------------------------------ arm_ctc

def test_arm_ctc(runs):
    r = runs("arm_ctc")
    (h1, m1), (h2, m2) = hold_move_errors(r, 1), hold_move_errors(r, 2)
    # Thesis: zero steady-state error in the holds. The computed torque is
    # exact (same parameters): ours is solver round-off; 1e-6 rad is 2e-5 of
    # the PD-only error.
    assert h1 < 1e-6 and h2 < 1e-6
    # Thesis: "about 0.05 rad" in the vertical parts. Ours is the cruise lag
    # of the unloaded PD loop, v/Kv = 8.33/173 = 0.0482 rad (exact, 1 %);
    # the thesis's one-digit 0.05 is matched within its rounding (+/- 0.005).
    # Our cruise speed is our trajectory's (the thesis gives none): the thesis's
    # 0.05 suggests a cruise of 8.7 +/- 0.9 rad/s.
    kv = KP * MOTOR_NOMINAL.Km / (MOTOR_NOMINAL.R * MOTOR_NOMINAL.Bm + MOTOR_NOMINAL.Kb *
                                  MOTOR_NOMINAL.Km)
    for m in (m1, m2):
        assert m == pytest.approx(CRUISE / kv, rel=0.01)
        assert m == pytest.approx(0.05, abs=0.005)


def test_arm_ctc_ffc(runs):
    r = runs("arm_ctc_ffc")
    # Thesis: the error is "totally eliminated". With exact computed torque and
    # feed-forward the error obeys a stable homogeneous equation from zero:
    # ours is integration error. 1e-6 rad = 2e-5 of the 0.048 rad it removes.
    for k in (1, 2):
        assert np.max(np.abs(r[f"qm{k}_ref"] - r[f"qm{k}"])) < 1e-6


# ------------------------------------------------------------------ uncertainties

def test_arm_ctc_ffc_structured(runs):
    r = runs("arm_ctc_ffc_structured")
    (h1, m1), (h2, m2) = hold_move_errors(r, 1), hold_move_errors(r, 2)
    # Static balance with Table 3.1: the plant's gravity (accurate arm) minus
    # the controller's estimate (inaccurate arm), through the accurate motor.
    dg = gravity(ARM_ACCURATE) - gravity(ARM_NOMINAL)
    e1 = static_error(dg[0], 90, MOTOR_ACCURATE)     # 0.399
    e2 = static_error(dg[1], 220, MOTOR_ACCURATE)    # 0.0394
    assert h1 == pytest.approx(e1, rel=0.01)
    assert h2 == pytest.approx(e2, rel=0.01)
    # Thesis: hold 0.5 and 0.04 rad. The elbow agrees within its rounding
    # (0.035-0.045). The shoulder's 0.399 is 20 % below "about 0.5": the same
    # formula that gives the thesis's elbow number gives 0.40 for the shoulder,
    # for any mix of the Table 3.1 motor values (0.35-0.45), so the 0.5
    # is not a parameter reading; it is read off figure 3.14, whose holds start
    # right after the up-moves at 0.46 rad (below). 25 % as for all figure readings.
    assert h2 == pytest.approx(0.04, abs=0.005)
    assert h1 == pytest.approx(0.5, rel=0.25)
    # Moves: hold error plus the feed-forward's velocity deficit: the nominal
    # motor copy supplies (R Bm + Kb Km)/Km v, the plant needs it with the
    # accurate values; the difference / Kp (the PD supplies it) = 0.066 rad
    # at our cruise of 8.33 rad/s (the worst move is upward, where it adds).
    need = (MOTOR_ACCURATE.R * MOTOR_ACCURATE.Bm + MOTOR_ACCURATE.Kb * MOTOR_ACCURATE.Km) / \
        MOTOR_ACCURATE.Km
    have = (MOTOR_NOMINAL.R * MOTOR_NOMINAL.Bm + MOTOR_NOMINAL.Kb * MOTOR_NOMINAL.Km) / \
        MOTOR_NOMINAL.Km
    lag = (need - have) * CRUISE / KP
    assert m1 == pytest.approx(e1 + lag, rel=0.02)
    assert m2 == pytest.approx(e2 + lag, rel=0.02)
    # Thesis: 0.5 and 0.12 rad. Ours 0.463 and 0.105; both below, by the same
    # 0.015-0.04 rad: the lag is proportional to the cruise speed, which the
    # thesis does not give -- 0.12 for the elbow would need ~10 rad/s.
    assert m1 == pytest.approx(0.5, rel=0.25)
    assert m2 == pytest.approx(0.12, rel=0.25)


def test_arm_ctc_ffc_unstructured(runs):
    r = runs("arm_ctc_ffc_unstructured")
    e1 = r["qm1_ref"] - r["qm1"]
    e2 = r["qm2_ref"] - r["qm2"]
    t = r.time
    before = t < 5.0
    # Thesis: the errors "began to appear at t = 5 sec". Before: the exact
    # controller case, solver error only (1e-6 rad as in arm_ctc_ffc).
    assert np.max(np.abs(e1[before])) < 1e-6 and np.max(np.abs(e2[before])) < 1e-6
    # They appear at 5 s: above 1 mrad within 10 ms of the step (the PD loop's
    # time constant is 5 ms).
    onset = t[np.argmax((np.abs(e1) > 1e-3) | (np.abs(e2) > 1e-3))]
    assert 5.0 <= onset < 5.01
    # The thesis gives no number; ours is the static balance of the
    # disturbance torques 2.5 and 2 N.m through the gears (1 %).
    sel = (t >= 5.45) & (t <= 5.9)
    assert np.mean(np.abs(e1[sel])) == pytest.approx(static_error(2.5, 90), rel=0.01)
    assert np.mean(np.abs(e2[sel])) == pytest.approx(static_error(2.0, 220), rel=0.01)
