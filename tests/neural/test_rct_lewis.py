"""Reference compensation (issue 11 point 3) and the Lewis controller (point 4): training rules
against NumPy (refcomp_numpy), learning-curve claims, bounded weights, generalisation.

Tolerances are stated where they are used.
"""

import numpy as np
import pytest
import fmpy

from refcomp_numpy import lewis_rates, rct_forward, rct_step, spread


def test_numpy_rct_step_descends():
    """The reference's own sanity: a small step lowers |v - c_change|, i.e. the compensation
    c = Kp phi_p + Kd phi_v moves along v (c(w1) - c(w0) = eta J J' v, positive along v)."""
    rng = np.random.default_rng(3)
    V, W = rng.normal(size=(4, 4)), rng.normal(size=(4, 5))
    x, v = rng.normal(size=3), rng.normal(size=2)
    V1, W1 = rct_step(V, W, x, v, 1e-6, 2.0, 0.5)
    G = np.array([[2.0, 0, 0.5, 0], [0, 2.0, 0, 0.5]])
    dc = G @ (rct_forward(V1, W1, x) - rct_forward(V, W, x))
    assert dc @ v > 0


def test_rct_training_matches_numpy(neural_fmus):
    """Weights of Examples.RCTTraining after k samples (every 0.1 s from t = 0) = k NumPy steps on
    the same signals, to 1e-12 (round-off of a few hundred operations on O(1) weights)."""
    r = fmpy.simulate_fmu(str(neural_fmus["rct_training"]), stop_time=0.55, output_interval=0.05)
    V = spread(4, 4, 0.8)
    W = np.zeros((4, 5))
    done = 0
    for row in r:
        k = int(np.floor(row["time"] / 0.1 + 1e-9)) + 1
        while done < k:
            t = done * 0.1
            x = [np.sin(2 * t), 0.5 + t, np.cos(3 * t)]
            v = [1.5 * np.cos(t), -0.8 + 2 * t]
            V, W = rct_step(V, W, x, v, 0.05, 2.0, 0.5)
            done += 1
        gotV = np.array([[row[f"V[{i},{j}]"] for j in range(1, 5)] for i in range(1, 5)])
        gotW = np.array([[row[f"W[{i},{j}]"] for j in range(1, 6)] for i in range(1, 5)])
        np.testing.assert_allclose(gotV, V, rtol=0, atol=1e-12)
        np.testing.assert_allclose(gotW, W, rtol=0, atol=1e-12)
        assert np.abs(W).max() > 0.1          # the weights did move
        x = [np.sin(2 * row["time"]), 0.5 + row["time"], np.cos(3 * row["time"])]
        y = rct_forward(V, W, x)
        np.testing.assert_allclose([row["phi_p[1]"], row["phi_p[2]"], row["phi_v[1]"],
                                    row["phi_v[2]"]], y, rtol=0, atol=1e-12)


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_lewis_rates_match_numpy(neural_fmus, seed):
    """Functions.lewisRates at random weights, input and filtered error = the matrix form of
    Table I, to 1e-13 relative to the largest term."""
    rng = np.random.default_rng(seed)
    nx, nh = 3, 4
    W, V = rng.normal(size=(nh + 1, 2)), rng.normal(size=(nx + 1, nh))
    x, r = rng.normal(size=nx), rng.normal(size=2)
    start = {f"W0[{i + 1},{j + 1}]": W[i, j] for i in range(nh + 1) for j in range(2)}
    start |= {f"V0[{i + 1},{j + 1}]": V[i, j] for i in range(nx + 1) for j in range(nh)}
    start |= {f"x0[{i + 1}]": x[i] for i in range(nx)} | {f"r0[{i + 1}]": r[i] for i in range(2)}
    res = fmpy.simulate_fmu(str(neural_fmus["lewis_rates"]), stop_time=0.1, output_interval=0.1,
                            start_values=start)[-1]
    dW, dV, y = lewis_rates(W, V, x, r, 0.7, 1.3, 0.2)
    got_dW = np.array([[res[f"dW[{i + 1},{j + 1}]"] for j in range(2)] for i in range(nh + 1)])
    got_dV = np.array([[res[f"dV[{i + 1},{j + 1}]"] for j in range(nh)] for i in range(nx + 1)])
    scale = max(np.abs(dW).max(), np.abs(dV).max())
    np.testing.assert_allclose(got_dW, dW, rtol=0, atol=1e-13 * scale)
    np.testing.assert_allclose(got_dV, dV, rtol=0, atol=1e-13 * scale)
    np.testing.assert_allclose([res["y[1]"], res["y[2]"]], y, rtol=0, atol=1e-13 * np.abs(y).max())


# ------------------------------------------------------------------ 100 s learning runs

def _run(fmu_dir, name, stop_time=None, **over):
    from pyharness import scenarios as sc
    from pyharness.nn_study import STUDY_DIR
    from pyharness.runner import run_scenario
    spec = sc.load_scenario(STUDY_DIR / f"{name}.toml", parameter_sets=sc.load_parameter_sets())
    return run_scenario(spec, fmu_dir=fmu_dir, write=False, overrides=over, stop_time=stop_time)


def _rms(res, period=5.0, start=0.0):
    from pyharness.nn_study import period_errors
    m = res.time >= start - 1e-9
    return np.array([period_errors(res.time[m], res.signals[f"{q}_ref"][m], res.signals[q][m],
                                   period, start)[0] for q in ("qm1", "qm2")])


LEWIS_STOP = 30.0
"""The Lewis tests run 6 periods of the 100 s study: the curve is flat from period 3 on (the
100 s study, README: 1.0e-4 / 1.1e-4 rad from period 3 to 20), and 6 periods cost 30 % of 20."""


@pytest.fixture(scope="module")
def lewis_run(neural_fmus):
    return _run(neural_fmus["nnlewis"].parent, "arm_nnlewis_learning", stop_time=LEWIS_STOP)


def test_lewis_learning_curve(lewis_run):
    """Lewis controller over 6 periods: the last period's RMS error is below 5e-4 rad on both
    motors (measured 1.02e-4 / 1.10e-4, a margin of 4.5 for solver and gain changes) and the
    shoulder's is below a tenth of its first period's (measured 0.084); the elbow's first period,
    before the disturbance, is already small (1.9e-4 rad) and the error left is that of the moves,
    which does not fall (period 1: 1.44e-4 rad RMS over the moves, period 6: 1.41e-4), so the
    elbow's last/first ratio stays above 0.3 (measured 0.57): the issue's ratio target is missed
    on the elbow for that reason. Flat from period 4 (period 6 within 10 % of period 4, measured
    0.3 %). Peak voltage below the 12 V rating (measured 11.50 V)."""
    c = _rms(lewis_run)
    assert c.shape == (2, 6)
    assert np.all(c[:, -1] < 5e-4)
    assert c[0, -1] < 0.1 * c[0, 0]
    assert c[1, -1] > 0.3 * c[1, 0]
    np.testing.assert_allclose(c[:, -1], c[:, 3], rtol=0.1)
    assert max(np.abs(lewis_run.signals["v1"]).max(), np.abs(lewis_run.signals["v2"]).max()) < 12


def test_lewis_weights_stay_bounded(lewis_run):
    """||diag(W, V)||_F over the 6 periods: finite, below 10 everywhere, and never climbing: each
    period's largest value is not above the one before (measured 2.445, 2.424, 2.414, 2.406, 2.399,
    2.391: the e-modification leak pulls the norm down under the persistent disturbance; the
    100 s study continues the same way, 2.35 in 50-75 s and 2.31 in 75-100 s); it stays above half
    its start value (the network is not switched off)."""
    t, z = lewis_run.time, lewis_run.signals["nn_normZ"]
    assert np.all(np.isfinite(z)) and z.max() < 10
    peaks = [z[(t >= a) & (t < a + 5.0)].max() for a in np.arange(0.0, LEWIS_STOP, 5.0)]
    assert len(peaks) == 6
    assert np.all(np.diff(peaks) <= 0)
    assert z.min() > 0.5 * z[0]


def test_rct_learning_curve(neural_fmus):
    """Reference compensation over 20 periods: the shoulder's last-period RMS error is below a
    tenth of its first (measured 0.066), the elbow's below 0.8 of its first (measured 0.65), both
    still above 1e-3 rad (measured 1.3e-2 / 2.1e-2: the target is not met) and still falling
    (period 20 below period 10 on both motors); peak voltage below 12 V (measured 11.86 V)."""
    res = _run(neural_fmus["rct"].parent, "arm_rct_learning")
    c = _rms(res)
    assert c[0, -1] < 0.1 * c[0, 0]
    assert c[1, -1] < 0.8 * c[1, 0]
    assert np.all(c[:, -1] > 1e-3)
    assert np.all(c[:, -1] < c[:, 9])
    assert max(np.abs(res.signals["v1"]).max(), np.abs(res.signals["v2"]).max()) < 12


def test_learning_verdicts():
    """The target's verdict on made-up curves: met only when both motors end below 1e-3 rad and
    a tenth of their first period, with |v| <= 12 V; each reason is named."""
    from pyharness.nn_study import learning_verdicts
    good = {"rms": np.array([[1e-2, 5e-4], [2e-2, 9e-4]]), "peak_v": (11.0, 2.0)}
    ratio = {"rms": np.array([[1e-3, 5e-4], [2e-2, 9e-4]]), "peak_v": (11.0, 2.0)}
    volts = {"rms": np.array([[1e-2, 5e-4], [2e-2, 9e-4]]), "peak_v": (12.5, 2.0)}
    v = learning_verdicts({"good": good, "ratio": ratio, "volts": volts, "bad": {"error": "x"}})
    assert v["good"] == (True, "met")
    assert not v["ratio"][0] and "shoulder last/first 0.5" in v["ratio"][1]
    assert not v["volts"][0] and "12.5 V > 12 V" in v["volts"][1]
    assert v["bad"] == (False, "failed")


def test_rct_generalisation_carries_over(neural_fmus):
    """After the 20 periods, on the unseen pattern (amplitude 14 rad, moves of 1.2 s): the first
    period's RMS error with the learnt weights is below a fifth of a fresh start's on the shoulder
    (measured 0.09) and below the fresh start's on the elbow (measured 0.49)."""
    from pyharness.nn_study import run_generalisation
    g = run_generalisation(["arm_rct_learning"], fmu_dir=neural_fmus["rct"].parent,
                           new_periods=2)["arm_rct_learning"]
    cont, fresh = g["continued"]["rms"], g["fresh"]["rms"]
    assert cont.shape == fresh.shape == (2, 2)
    assert cont[0, 0] < 0.2 * fresh[0, 0]
    assert cont[1, 0] < fresh[1, 0]
