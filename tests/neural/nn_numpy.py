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


# ---------------------------------------------------------------- Levenberg-Marquardt
# Written from the textbook statement (Hagan et al., Neural Network Design, ch. 12;
# Marquardt 1963), not from the Modelica functions: the weights are packed into one
# vector, the Jacobian is formed with NumPy outer products and the damped normal
# equations are solved by numpy.linalg.solve.

def pack(w):
    """The 17 weights as one vector ``[W1 row by row, b1, W2 row by row, b2]``."""
    W1, b1, W2, b2 = w
    return np.concatenate([np.ravel(W1), b1, np.ravel(W2), b2]).astype(float)


def unpack(v):
    """Inverse of :func:`pack`."""
    v = np.asarray(v, float)
    return v[:6].reshape(3, 2), v[6:9], v[9:15].reshape(2, 3), v[15:17]


def jacobian(w, x):
    """``dy/dw`` (2, 17) of the network at ``w`` for input ``x``, from the chain rule."""
    W1, b1, W2, b2 = w
    x = np.asarray(x, float)
    a1 = logsig(W1 @ x + b1)
    D = np.diag(a1 * (1 - a1))
    dy_dn1 = W2 @ D                                   # (2, 3)
    dW1 = np.einsum("ki,j->kij", dy_dn1, x).reshape(2, 6)
    dW2 = np.kron(np.eye(2), a1)                      # y_k = sum_i W2[k, i] a1[i]
    return np.hstack([dW1, dy_dn1, dW2, np.eye(2)])


def lm_step(w, x, e, mu, beta=10.0, mu_min=1e-6, mu_max=1e10):
    """One Levenberg-Marquardt trial towards the target ``forward(w, x) + e``.

    Returns
    -------
    (tuple of numpy.ndarray, float)
        The weights (the trial's if it lowered the squared error, else ``w``) and the next mu.
    """
    e = np.asarray(e, float)
    J = jacobian(w, x)
    target = forward(w, x) + e
    dw = np.linalg.solve(J.T @ J + mu * np.eye(17), J.T @ e)
    trial = unpack(pack(w) + dw)
    r = target - forward(trial, x)
    if r @ r < e @ e:
        return trial, max(mu / beta, mu_min)
    return tuple(np.array(a, float) for a in w), min(mu * beta, mu_max)


def thesis_output_lm(x, e, n_iter, mu0=0.01, beta=10.0, mu_min=1e-6, mu_max=1e10):
    """Thesis mode with LM: from the initial weights, ``n_iter`` trials towards y0 + e."""
    w = initial_weights()
    target = forward(w, x) + np.asarray(e, float)
    mu = mu0
    for _ in range(n_iter):
        w, mu = lm_step(w, x, target - forward(w, x), mu, beta, mu_min, mu_max)
    return forward(w, x)
