"""Neural controllers of chapter 4: training rule, online learning, scenario numbers.

Tolerances of the comparisons with the thesis (test_*_vs_thesis): the thesis gives
one or two digits ("about 0.04 rad"), and our pick-and-place reference is our own
formula (the thesis gives none), so a hold/move error is accepted within 35 % of
the thesis's value where the mechanism is the same. Where our value differs for a
reason we identified, the test pins our value and the docstring gives the reason.
"""

import numpy as np
import pytest
import fmpy

from nn_numpy import forward, initial_weights, thesis_output, train_step
from pyharness.table41 import run_controller

SCENARIO_OF = {"ArmTracking_Scenarios_ArmOTC": "arm_otc", "ArmTracking_Scenarios_ArmFEL": "arm_fel",
               "ArmTracking_Scenarios_ArmOTCOnline": "arm_otc_online",
               "ArmTracking_Scenarios_ArmFELOnline": "arm_fel_online",
               "ArmTracking_Scenarios_ArmFELLM": "studies/arm_fel_lm"}


def _errors(fmu, start=None, stop_time=None):
    # the scenario of the same name as the FMU's model, run on the FMU built for the test
    out = run_controller(SCENARIO_OF[fmu.stem], start, fmu_dir=fmu.parent, stop_time=stop_time)
    mm = out["metrics"].motors
    return mm["qm1"], mm["qm2"], out


def test_training_rule_matches_numpy(neural_fmus):
    """Online weights after k samples = k NumPy steps of eqs 4.12-4.17; thesis output too."""
    r = fmpy.simulate_fmu(str(neural_fmus["training"]), stop_time=0.55, output_interval=0.05)
    Ts = 0.1
    for row in r[1:]:
        t = row["time"]
        k = int(np.floor(t / Ts + 1e-9)) + 1           # samples at 0, Ts, ... <= t
        w = initial_weights()
        for j in range(k):
            tj = j * Ts
            w = train_step(w, [1 + tj, 2 - 3 * tj], [0.5 * np.cos(tj), -0.3 + tj], 0.1)
        W1 = np.array([[row[f"W1[{i},{j}]"] for j in (1, 2)] for i in (1, 2, 3)])
        b1 = np.array([row[f"b1[{i}]"] for i in (1, 2, 3)])
        W2 = np.array([[row[f"W2[{i},{j}]"] for j in (1, 2, 3)] for i in (1, 2)])
        b2 = np.array([row[f"b2[{i}]"] for i in (1, 2)])
        for got, want in zip((W1, b1, W2, b2), w):
            np.testing.assert_allclose(got, want, rtol=1e-12, atol=1e-13)
        x, e = [1 + t, 2 - 3 * t], [0.5 * np.cos(t), -0.3 + t]
        np.testing.assert_allclose([row["y[1]"], row["y[2]"]], forward(w, x), rtol=1e-12)
        np.testing.assert_allclose([row["yThesis[1]"], row["yThesis[2]"]],
                                   thesis_output(x, e, 39), rtol=1e-10)


def test_thesis_mode_is_a_static_gain():
    """Thesis mode = y0(x) + K(x) e with K about 2 alpha N (1 + |a1|^2) for small e."""
    x = [0.0, 0.0]
    y0 = thesis_output(x, [0, 0], 40)
    a1 = 1 / (1 + np.exp(0.3))
    K = (thesis_output(x, [1e-6, 0], 40)[0] - y0[0]) / 1e-6
    assert K == pytest.approx(2 * 0.1 * 40 * (1 + 3 * a1 ** 2), rel=0.02)


@pytest.mark.parametrize("key,signal", [("fel_online", "pd"), ("otc_online", "pdff")])
def test_online_mode_learns(neural_fmus, key, signal):
    """Repeated trajectory, no disturbance: the PD effort of the 4th period < 1/2 of the 1st."""
    r = fmpy.simulate_fmu(str(neural_fmus[key]), stop_time=20, output_interval=1e-3,
                          start_values={"dist_tau1": 0, "dist_tau2": 0},
                          output=["u_pd1", "u_pd2", "nn_E"] +
                          (["u_ff1", "u_ff2"] if signal == "pdff" else []))
    t, E = r["time"], r["nn_E"]
    first = np.sqrt(np.mean(E[t < 5]))
    last = np.sqrt(np.mean(E[t >= 15]))
    assert last < 0.5 * first, (first, last)


def test_fel_vs_thesis(neural_fmus):
    """Table 4.1 FEL row and the PD outputs of figure 4.17 (0.36 V, 0.042 V).

    Elbow move: thesis 0.001 rad, ours 0.0045 rad. In thesis mode the network is a static
    gain K(x) on the PD output (y = y0(x) + K(x) u_pd), so the error is the needed voltage
    divided by Kp (1 + K(x)); on the elbow in a cruise it depends on x (the desired angle,
    our reference formula) through K(x): not a property of the network we can tune.
    """
    sh, el, out = _errors(neural_fmus["fel"])
    assert sh.ss_hold == pytest.approx(0.04, rel=0.35)
    assert sh.ss_move == pytest.approx(0.03, rel=0.35)
    assert el.ss_hold == pytest.approx(0.005, rel=0.35)
    assert 0.003 < el.ss_move < 0.006
    assert out["pd_final"][0] == pytest.approx(0.36, rel=0.1)
    assert out["pd_final"][1] == pytest.approx(0.042, rel=0.1)


def test_otc_vs_thesis(neural_fmus):
    """OTC: hold errors about 0.006 rad on both motors as the thesis.

    Move errors: thesis 0.006 rad, ours 0.048 rad. The index is (u_pd + u_ff)^2: driving it
    to zero makes u_pd cancel the feed-forward, so in a cruise u_pd = -u_ff + small and the
    error is u_ff/Kp = (R Bm + Kb Km)/(Km Kp) * velocity, the PD-only velocity lag (0.048 rad
    at 8.33 rad/s). The thesis's claim would need an index without u_ff.
    """
    sh, el, _ = _errors(neural_fmus["otc"])
    assert sh.ss_hold == pytest.approx(0.006, rel=0.35)
    assert el.ss_hold == pytest.approx(0.006, rel=0.35)
    lag = (3.5 * 1e-4 + 0.047 ** 2) / (0.047 * 9.42) * 10 / (1.5 - 0.3)
    assert sh.ss_move == pytest.approx(lag, rel=0.05)
    assert el.ss_move == pytest.approx(lag, rel=0.05)


def test_scenarios_run_nominal(neural_fmus):
    """The same FMUs run without the disturbance (parameter defaults are only defaults)."""
    for key in ("otc", "fel"):
        sh, el, _ = _errors(neural_fmus[key], {"dist_tau1": 0, "dist_tau2": 0})
        assert sh.peak_after_disturbance is None
        assert sh.ss_hold < 0.1
