"""Issue 11: the iteration study (point 1) and the learning curves (point 5).

References: closed forms (RMS of a sine; the cruise lag of the PD loop), the NumPy network of
``nn_numpy`` (thesis-mode gain c(x) N, Levenberg-Marquardt target), and ratios the 1/N law
predicts. Tolerances are stated where they are used.
"""

import math

import numpy as np
import pytest
import fmpy

from nn_numpy import forward, initial_weights, thesis_output
from pyharness.nn_study import period_errors
from pyharness.table41 import run_controller


def _table41(fmu, start, scenario):
    mm = run_controller(scenario, start, fmu_dir=fmu.parent)["metrics"].motors
    return np.array([mm["qm1"].ss_hold, mm["qm1"].ss_move, mm["qm2"].ss_hold, mm["qm2"].ss_move])


def _curves(fmu_dir, name, stop_time=None, **over):
    from pyharness import scenarios as sc
    from pyharness.nn_study import STUDY_DIR
    from pyharness.runner import run_scenario
    spec = sc.load_scenario(STUDY_DIR / f"{name}.toml", parameter_sets=sc.load_parameter_sets())
    res = run_scenario(spec, fmu_dir=fmu_dir, write=False, overrides=over, stop_time=stop_time)
    return np.array([period_errors(res.time, res.signals[f"{m}_ref"], res.signals[m], 5.0)[0]
                     for m in ("qm1", "qm2")])


def test_period_errors_of_a_sine():
    """|a sin(2 pi t / P)| has RMS a / sqrt(2) and peak a in every period."""
    t = np.linspace(0, 20, 20001)
    rms, peak = period_errors(t, 0.3 * np.sin(2 * np.pi * t / 5), 0 * t, 5.0)
    assert len(rms) == 4
    np.testing.assert_allclose(rms, 0.3 / math.sqrt(2), rtol=1e-6)
    np.testing.assert_allclose(peak, 0.3, rtol=1e-6)


def test_thesis_gain_grows_linearly_with_N():
    """The NumPy thesis-mode output is y0(x) + c(x) N e for small e: c(0) = 0.310, c(10) = 0.800,
    y0 independent of N (so more iterations only raise the gain on the PD output)."""
    for x, c in (([0.0, 0.0], 0.310), ([10.0, 10.0], 0.800)):
        for N in (1, 40, 320):
            y0 = thesis_output(x, [0, 0], N)
            np.testing.assert_allclose(y0, forward(initial_weights(), x), rtol=1e-12)
            K = (thesis_output(x, [1e-7, 0], N)[0] - y0[0]) / 1e-7
            assert K == pytest.approx(c * N, rel=2e-3)


def test_fel_errors_fall_as_one_over_N(neural_fmus):
    """Thesis-mode FEL: doubling N from 80 to 160 halves all four Table 4.1 errors (within 2 %:
    the error is (v - y0)/(Kp (1 + c N)), and 1/(1 + c N) halves to 0.6 % at c N >= 25)."""
    e80 = _table41(neural_fmus["fel"], {"nn_N": 80}, "arm_fel")
    e160 = _table41(neural_fmus["fel"], {"nn_N": 160}, "arm_fel")
    np.testing.assert_allclose(e80 / e160, 2.0, rtol=0.02)


def test_otc_move_error_does_not_fall_with_N(neural_fmus):
    """Thesis-mode OTC: the hold errors fall as 1/N (N 40 -> 160: a quarter, within 2 %), the move
    errors stay at the PD cruise lag u_ff/Kp = (R Bm + Kb Km)/(Km Kp) * speed (within 1 %)."""
    e40 = _table41(neural_fmus["otc"], {"nn_N": 40}, "arm_otc")
    e160 = _table41(neural_fmus["otc"], {"nn_N": 160}, "arm_otc")
    np.testing.assert_allclose(e40[[0, 2]] / e160[[0, 2]], 4.0, rtol=0.02)
    lag = (3.5 * 1e-4 + 0.047 ** 2) / (0.047 * 9.42) * 10 / (1.5 - 0.3)
    np.testing.assert_allclose(e160[[1, 3]], lag, rtol=0.01)
    np.testing.assert_allclose(e40[[1, 3]], lag, rtol=0.01)


def test_fel_thesis_lm_output_is_y0_plus_pd(neural_fmus):
    """Thesis-mode LM in the loop: at every sample the network output equals the initial
    network's output plus the PD output (NumPy forward pass on x = desired angles), to 1e-9 V."""
    r = fmpy.simulate_fmu(str(neural_fmus["fel_lm"]), stop_time=10, output_interval=1e-2,
                          output=["qm1_ref", "u_pd1", "u_pd2", "nn_y1", "nn_y2"])
    w0 = initial_weights()
    y0 = np.array([forward(w0, [q, q]) for q in r["qm1_ref"]])
    np.testing.assert_allclose(r["nn_y1"], y0[:, 0] + r["u_pd1"], rtol=0, atol=1e-9)
    np.testing.assert_allclose(r["nn_y2"], y0[:, 1] + r["u_pd2"], rtol=0, atol=1e-9)


def test_thesis_mode_does_not_learn_over_periods(neural_fmus):
    """Thesis-mode FEL over 6 periods (30 s of the 100 s study): from period 2 on (the disturbance
    is on) every period's RMS error equals period 2's within 0.5 %: nothing carries over from one
    period to the next."""
    c = _curves(neural_fmus["fel"].parent, "arm_fel_learning", stop_time=30.0)
    assert c.shape == (2, 6)
    for rms in c:
        np.testing.assert_allclose(rms[1:], rms[1], rtol=5e-3)


ONLINE = ("arm_fel_online_learning", "arm_fel_lm_online_learning",
          "arm_otc_online_learning", "arm_otc_lm_online_learning")


@pytest.fixture(scope="module")
def online_runs(neural_fmus):
    """The generalisation study of the online networks, 2 periods of the new pattern: one run per
    controller gives both the learning curve (the 20 periods before the switch at 100 s) and the
    continued errors; plus the fresh start on the new pattern."""
    from pyharness.nn_study import run_generalisation
    return run_generalisation(ONLINE, fmu_dir=neural_fmus["fel_online"].parent, new_periods=2,
                              learning=True)


def test_online_fel_learning_curves(online_runs):
    """FEL online over 20 periods, steepest descent (alpha 0.02) and Levenberg-Marquardt (mu >= 10):
    the last period's RMS error is below 0.15 (shoulder) and 0.7 (elbow) times the first's;
    the curves have flattened (period 20 within 10 % of period 10); LM ends below steepest descent
    on both motors; neither reaches 1e-3 rad (measured: 0.017 / 0.014 rad with LM)."""
    sd = online_runs["arm_fel_online_learning"]["learning"]["rms"]
    lm = online_runs["arm_fel_lm_online_learning"]["learning"]["rms"]
    for c in (sd, lm):
        assert c.shape == (2, 20)
        assert c[0, -1] < 0.15 * c[0, 0]
        assert c[1, -1] < 0.7 * c[1, 0]
        np.testing.assert_allclose(c[:, -1], c[:, 9], rtol=0.1)
        assert np.all(c[:, -1] > 1e-3)
    assert np.all(lm[:, -1] < sd[:, -1])


@pytest.mark.parametrize("name", ONLINE)
def test_online_generalisation_carries_over(online_runs, name):
    """After the 20 periods, on the unseen pattern (amplitude 14 rad, moves of 1.2 s): the first
    period's RMS error with the learnt weights is below 0.3 of a fresh start's on the shoulder
    (measured 0.22 FEL, 0.19 FEL-LM, 0.11 OTC, 0.10 OTC-LM) and below the fresh start's on the
    elbow (measured 0.74, 0.67, 0.14, 0.11); and the continued run starts where learning ended,
    not from the fresh start's level: its first new period is within a factor 3 of the last
    learnt one (measured 1.8-2.1: the new pattern is faster)."""
    g = online_runs[name]
    cont, fresh, learnt = g["continued"]["rms"], g["fresh"]["rms"], g["learning"]["rms"]
    assert cont.shape == fresh.shape == (2, 2)
    assert cont[0, 0] < 0.3 * fresh[0, 0]
    assert cont[1, 0] < fresh[1, 0]
    assert np.all(cont[:, 0] < 3 * learnt[:, -1])
