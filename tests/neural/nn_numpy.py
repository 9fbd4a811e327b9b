"""Independent NumPy implementation of the 2-3-2 perceptron and its training (eqs 4.12-4.17).

Written from the thesis's equations, element by element (eq 4.12-4.13 form), not from
the Modelica code, so that the comparison checks the Modelica matrices and loops.
"""

from __future__ import annotations

import numpy as np

W1_START, B1_START, W2_START, B2_START = 0.5, -0.3, 0.2, -1.0
"""Appendix D's initial values of every element of W1, b1, W2, b2."""


def initial_weights():
    """Appendix D's initial weights.

    Returns
    -------
    tuple of numpy.ndarray
        ``W1`` (3, 2), ``b1`` (3,), ``W2`` (2, 3), ``b2`` (2,).
    """
    return (np.full((3, 2), W1_START), np.full(3, B1_START),
            np.full((2, 3), W2_START), np.full(2, B2_START))


def logsig(n):
    """Log-sigmoid ``1 / (1 + exp(-n))``."""
    return 1.0 / (1.0 + np.exp(-np.asarray(n, dtype=float)))


def forward(w, x):
    """Network output ``W2 logsig(W1 x + b1) + b2``.

    Parameters
    ----------
    w : tuple of numpy.ndarray
        ``(W1, b1, W2, b2)``.
    x : array_like, shape (2,)

    Returns
    -------
    numpy.ndarray, shape (2,)
    """
    W1, b1, W2, b2 = w
    return W2 @ logsig(W1 @ np.asarray(x, float) + b1) + b2


def train_step(w, x, e, alpha=0.1):
    """One steepest-descent step on the teaching signal ``e`` = target - output.

    Parameters
    ----------
    w : tuple of numpy.ndarray
        ``(W1, b1, W2, b2)`` before the step.
    x, e : array_like, shape (2,)
    alpha : float

    Returns
    -------
    tuple of numpy.ndarray
        The weights after the step.
    """
    W1, b1, W2, b2 = (np.array(a, dtype=float) for a in w)
    x = np.asarray(x, float)
    e = np.asarray(e, float)
    a1 = logsig(W1 @ x + b1)
    s2 = -2.0 * e                                    # eq 4.16, linear output: F' = I
    s1 = np.array([a1[i] * (1 - a1[i]) * sum(W2[k, i] * s2[k] for k in range(2))
                   for i in range(3)])               # eq 4.17
    W1n = np.array([[W1[i, j] - alpha * s1[i] * x[j] for j in range(2)] for i in range(3)])
    b1n = np.array([b1[i] - alpha * s1[i] for i in range(3)])
    W2n = np.array([[W2[k, i] - alpha * s2[k] * a1[i] for i in range(3)] for k in range(2)])
    b2n = np.array([b2[k] - alpha * s2[k] for k in range(2)])
    return W1n, b1n, W2n, b2n


def thesis_output(x, e, n_iter, alpha=0.1):
    """Thesis-mode output: restart from the initial weights, ``n_iter`` steps on fixed (x, e).

    Parameters
    ----------
    x, e : array_like, shape (2,)
    n_iter : int
    alpha : float

    Returns
    -------
    numpy.ndarray, shape (2,)
    """
    w = initial_weights()
    for _ in range(n_iter):
        w = train_step(w, x, e, alpha)
    return forward(w, x)
