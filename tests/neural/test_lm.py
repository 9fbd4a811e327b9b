"""Levenberg-Marquardt training of the 2-3-2 perceptron (issue 11, point 2).

The reference is the NumPy LM of ``nn_numpy`` (packed weight vector, Jacobian from NumPy
outer products, ``numpy.linalg.solve`` on the 17 x 17 damped normal equations), written
from the textbook statement, not from the Modelica loops and Cholesky factorisation.
"""

import numpy as np
import pytest
import fmpy

from nn_numpy import (forward, initial_weights, jacobian, lm_step, pack, thesis_output_lm,
                      unpack)


def _signals(t):
    return [3 + t, -1 - t], [50 * np.cos(3 * t), -35 + 10 * t]


def test_numpy_jacobian_matches_finite_differences():
    """The reference's own Jacobian against central differences of its forward pass."""
    rng = np.random.default_rng(11)
    w = unpack(rng.normal(size=17))
    x = [0.7, -1.3]
    v = pack(w)
    fd = np.empty((2, 17))
    for p in range(17):
        d = np.zeros(17)
        d[p] = 1e-6
        fd[:, p] = (forward(unpack(v + d), x) - forward(unpack(v - d), x)) / 2e-6
    np.testing.assert_allclose(jacobian(w, x), fd, rtol=1e-7, atol=1e-9)


def test_numpy_lm_step_solves_the_damped_normal_equations():
    """One accepted NumPy trial: (J'J + mu I) dw = J'e holds, and a huge mu gives J'e/mu."""
    w = initial_weights()
    x, e = [1.0, 2.0], [0.3, -0.2]
    J = jacobian(w, x)
    for mu in (1e-3, 1e6):
        w1, mu1 = lm_step(w, x, e, mu)
        dw = pack(w1) - pack(w)
        # dw is read back as w1 - w: its round-off (1e-16 |w|) is multiplied by mu here
        np.testing.assert_allclose((J.T @ J + mu * np.eye(17)) @ dw, J.T @ np.array(e),
                                   rtol=0, atol=4e-16 * (1 + mu))
        assert mu1 == pytest.approx(mu / 10)
    np.testing.assert_allclose(dw, J.T @ np.array(e) / 1e6, rtol=1e-5)  # + O(|J|^2 / mu)


def test_lm_training_matches_numpy(neural_fmus):
    """Online LM weights and mu after k samples = k NumPy trials; thesis-mode LM output too."""
    r = fmpy.simulate_fmu(str(neural_fmus["lm_training"]), stop_time=0.55, output_interval=0.05)
    Ts = 0.1
    for row in r:
        t = row["time"]
        k = int(np.floor(t / Ts + 1e-9)) + 1           # samples at 0, Ts, ... <= t
        w, mu = initial_weights(), 0.01
        for j in range(k):
            w, mu = lm_step(w, *_signals(j * Ts), mu, 10.0, 1e-4, 1e10)
        got = np.array([row[f"W1[{i},{j}]"] for i in (1, 2, 3) for j in (1, 2)] +
                       [row[f"b1[{i}]"] for i in (1, 2, 3)] +
                       [row[f"W2[{i},{j}]"] for i in (1, 2) for j in (1, 2, 3)] +
                       [row[f"b2[{i}]"] for i in (1, 2)])
        np.testing.assert_allclose(got, pack(w), rtol=1e-11, atol=1e-12)
        assert row["mu"] == pytest.approx(mu, rel=1e-12)
        x, e = _signals(t)
        np.testing.assert_allclose([row["y[1]"], row["y[2]"]], forward(w, x), rtol=1e-11)
        # mu reaches 1e-6 there: cond(J'J + mu I) ~ 4e6, so Cholesky and LU agree to ~1e-9
        np.testing.assert_allclose([row["yThesis[1]"], row["yThesis[2]"]],
                                   thesis_output_lm(x, e, 8, mu0=1e-4), rtol=1e-8)


def test_thesis_lm_reaches_its_target_so_its_gain_is_one():
    """Thesis-mode LM fits y = y(initial weights) + e to round-off in a few trials: a gain of
    1 on the teaching signal, where N steepest-descent steps give c(x) N (0.31 N at x = 0)."""
    for x in ([0.0, 0.0], [10.0, 10.0], [0.1, -0.05]):
        y0 = forward(initial_weights(), x)
        for e in ([0.3, -0.04], [2.0, 0.5]):
            np.testing.assert_allclose(thesis_output_lm(x, e, 40), y0 + e, atol=1e-12)
