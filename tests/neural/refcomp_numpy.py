"""Independent NumPy statements of the reference-compensation (RCT) update and of the Lewis
tuning laws (issue 11, points 3 and 4).

RCT: the update is eta (dc/dw)' v, with c = Kp phi_p + Kd phi_v; dc/dw is taken by complex-step
differentiation of the forward pass (exact to round-off), not by hand-written backpropagation,
so the Modelica loops of Functions.rctStep are checked against a different route.
Lewis: the matrix form of Lewis, Yesildirek and Liu (1996), Table I, with NumPy products.
The initial-weight formula is the one documented in Neural.RCT / Neural.NNLewis.
"""

from __future__ import annotations

import numpy as np


def spread(rows, cols, scale, transpose=False):
    """``scale * sin(12.9898 i + 78.233 j)`` (1-based), the models' fixed pseudo-random start.

    Neural.RCT uses i = hidden neuron, j = input; Neural.NNLewis i = input, j = hidden neuron
    (its V is the transpose layout), so ``transpose`` only swaps what the indices mean.
    """
    i = np.arange(1, rows + 1)[:, None]
    j = np.arange(1, cols + 1)[None, :]
    return scale * np.sin(12.9898 * i + 78.233 * j)


# ------------------------------------------------------------------ RCT

def rct_forward(V, W, x):
    """``h = tanh(V [x; 1])``, ``y = W [h; 1]`` (works on complex weights too)."""
    h = np.tanh(V @ np.append(x, 1.0))
    return W @ np.append(h, 1.0)


def rct_step(V, W, x, v, eta, Kp, Kd):
    """One RCT update: w += eta (dc/dw)' v, dc/dw by complex step of :func:`rct_forward`."""
    G = np.array([[Kp, 0, Kd, 0], [0, Kp, 0, Kd]], float)   # c = G y
    w = np.concatenate([V.ravel(), W.ravel()]).astype(complex)
    nV = V.size
    J = np.empty((2, w.size))
    h = 1e-30
    for p in range(w.size):
        wp = w.copy()
        wp[p] += 1j * h
        y = rct_forward(wp[:nV].reshape(V.shape), wp[nV:].reshape(W.shape), x)
        J[:, p] = (G @ y).imag / h
    w1 = w.real + eta * J.T @ np.asarray(v, float)
    return w1[:nV].reshape(V.shape), w1[nV:].reshape(W.shape)


# ------------------------------------------------------------------ Lewis

def lewis_rates(W, V, x, r, F, G, kappa):
    """Table I of Lewis et al. (1996) with F = F I, G = G I.

    W: (nh + 1, 2), V: (nx + 1, nh), x: (nx,), r: (2,). Returns dW, dV, y = W' sigma(V' x).
    """
    xa = np.append(1.0, x)
    z = V.T @ xa
    s = 1 / (1 + np.exp(-z))
    sig = np.append(1.0, s)
    dsig = np.vstack([np.zeros(len(s)), np.diag(s * (1 - s))])      # sigma' (nh + 1, nh)
    r = np.asarray(r, float)
    rn = np.linalg.norm(r)
    dW = F * np.outer(sig, r) - F * np.outer(dsig @ (V.T @ xa), r) - kappa * F * rn * W
    dV = G * np.outer(xa, dsig.T @ (W @ r)) - kappa * G * rn * V
    return dW, dV, W.T @ sig
