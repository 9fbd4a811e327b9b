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
