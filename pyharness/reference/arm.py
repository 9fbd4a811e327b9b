"""Reference kinematics and dynamics of the 2-DOF planar arm (sections 2.2, 2.3).

Joint angles ``q = (q1, q2)`` follow the DH convention of Table 2.2 (``q2`` is
relative to link 1). Gravity acts along the negative y axis of the arm plane,
consistent with the potential energies (2.19) and (2.25).

The dynamics are eqs. (2.28)-(2.29) rewritten as ``tau = M(q) qdd + h(q, qd)``
with the block-inertia term ``rho ABC (A^2 + B^2) / 12`` replaced by the link
inertia ``I_k`` about its own centre of mass, so that the two links may differ:

* ``d11 = m1 a1^2/4 + m2 (a1^2 + a2^2/4 + a1 a2 cos q2) + I1 + I2``
* ``d12 = d21 = m2 (a2^2/4 + a1 a2 cos(q2) / 2) + I2``
* ``d22 = m2 a2^2/4 + I2``
* ``h1 = -m2 a1 a2 sin(q2) qd1 qd2 - m2 a1 a2 sin(q2) qd2^2 / 2
  + m1 g a1 cos(q1) / 2 + m2 g (a2 cos(q1+q2) / 2 + a1 cos q1)``
* ``h2 = m2 a1 a2 sin(q2) qd1^2 / 2 + m2 g a2 cos(q1+q2) / 2``

Appendix C's ``Estimated_h`` writes ``m2*a1*a2*sin(theta2)+theta1dot*theta2dot``
where eq. (2.28) has a product; the equation above follows (2.28).
"""

from __future__ import annotations

import math

import numpy as np

from .params import ARM_NOMINAL, ArmParams

__all__ = [
    "dynamics_terms",
    "mass_matrix",
    "h_vector",
    "inverse_dynamics",
    "forward_dynamics",
    "energy",
    "forward_kinematics",
    "inverse_kinematics",
    "jacobian",
]


def dynamics_terms(q1, q2, qd1, qd2, params: ArmParams = ARM_NOMINAL):
    """Elements of ``M(q)`` and ``h(q, qd)``; works on scalars or arrays.

    Parameters
    ----------
    q1, q2 : float or numpy.ndarray
        Joint angles [rad].
    qd1, qd2 : float or numpy.ndarray
        Joint speeds [rad/s].
    params : ArmParams, optional
        Arm parameters (default: nominal set).

    Returns
    -------
    d11, d12, d22, h1, h2 : float or numpy.ndarray
        Mass-matrix elements (``d21 = d12``) and the Coriolis/centrifugal/
        gravity vector.
    """
    p = params
    c1, c2 = np.cos(q1), np.cos(q2)
    s2 = np.sin(q2)
    c12 = np.cos(q1 + q2)
    m2a1a2 = p.m2 * p.a1 * p.a2
    d22 = p.m2 * p.a2 ** 2 / 4.0 + p.I2
    d12 = d22 + m2a1a2 * c2 / 2.0
    d11 = (p.m1 * p.a1 ** 2 / 4.0
           + p.m2 * (p.a1 ** 2 + p.a2 ** 2 / 4.0 + p.a1 * p.a2 * c2)
           + p.I1 + p.I2)
    g2 = p.m2 * p.g * p.a2 * c12 / 2.0
    h1 = (-m2a1a2 * s2 * qd1 * qd2 - m2a1a2 * s2 * qd2 ** 2 / 2.0
          + p.m1 * p.g * p.a1 * c1 / 2.0 + p.m2 * p.g * p.a1 * c1 + g2)
    h2 = m2a1a2 * s2 * qd1 ** 2 / 2.0 + g2
    return d11, d12, d22, h1, h2


def mass_matrix(q, params: ArmParams = ARM_NOMINAL) -> np.ndarray:
    """Inertia matrix ``M(q)`` (``D(theta)`` in section 3.2).

    Parameters
    ----------
    q : array_like, shape (2,) or (2, N)
        Joint angles [rad].
    params : ArmParams, optional
        Arm parameters.

    Returns
    -------
    numpy.ndarray, shape (2, 2) or (2, 2, N)
        Symmetric inertia matrix [kg m^2].
    """
    q = np.asarray(q, dtype=float)
    d11, d12, d22, _, _ = dynamics_terms(q[0], q[1], 0.0, 0.0, params)
    # d22 does not depend on q: broadcast it to the shape of the others.
    d11, d12, d22 = np.broadcast_arrays(d11, d12, d22)
    return np.array([[d11, d12], [d12, d22]])


def h_vector(q, qd, params: ArmParams = ARM_NOMINAL) -> np.ndarray:
    """Coriolis, centrifugal and gravity torques ``h(q, qd)``.

    Parameters
    ----------
    q, qd : array_like, shape (2,) or (2, N)
        Joint angles [rad] and speeds [rad/s].
    params : ArmParams, optional
        Arm parameters.

    Returns
    -------
    numpy.ndarray, shape (2,) or (2, N)
        Torques [N m].
    """
    q = np.asarray(q, dtype=float)
    qd = np.asarray(qd, dtype=float)
    _, _, _, h1, h2 = dynamics_terms(q[0], q[1], qd[0], qd[1], params)
    return np.array([h1, h2])


def inverse_dynamics(q, qd, qdd, params: ArmParams = ARM_NOMINAL) -> np.ndarray:
    """Joint torques ``tau = M(q) qdd + h(q, qd)`` (eqs. 2.28, 2.29).

    Parameters
    ----------
    q, qd, qdd : array_like, shape (2,) or (2, N)
        Joint angles, speeds and accelerations.
    params : ArmParams, optional
        Arm parameters.

    Returns
    -------
    numpy.ndarray, shape (2,) or (2, N)
        Joint torques [N m].
    """
    q, qd, qdd = (np.asarray(v, dtype=float) for v in (q, qd, qdd))
    d11, d12, d22, h1, h2 = dynamics_terms(q[0], q[1], qd[0], qd[1], params)
    return np.array([d11 * qdd[0] + d12 * qdd[1] + h1,
                     d12 * qdd[0] + d22 * qdd[1] + h2])


def forward_dynamics(q, qd, tau, params: ArmParams = ARM_NOMINAL) -> np.ndarray:
    """Joint accelerations ``qdd = M(q)^-1 (tau - h(q, qd))``.

    Parameters
    ----------
    q, qd, tau : array_like, shape (2,) or (2, N)
        Joint angles, speeds and applied joint torques.
    params : ArmParams, optional
        Arm parameters.

    Returns
    -------
    numpy.ndarray, shape (2,) or (2, N)
        Joint accelerations [rad/s^2].
    """
    q, qd, tau = (np.asarray(v, dtype=float) for v in (q, qd, tau))
    d11, d12, d22, h1, h2 = dynamics_terms(q[0], q[1], qd[0], qd[1], params)
    b1, b2 = tau[0] - h1, tau[1] - h2
    det = d11 * d22 - d12 * d12        # > 0: M is positive definite
    return np.array([(d22 * b1 - d12 * b2) / det, (d11 * b2 - d12 * b1) / det])


def energy(q, qd, params: ArmParams = ARM_NOMINAL):
    """Kinetic and potential energy ``(0.5 qd' M qd, P)`` with P from eq. (2.27).

    Parameters
    ----------
    q, qd : array_like, shape (2,) or (2, N)
        Joint angles and speeds.
    params : ArmParams, optional
        Arm parameters.

    Returns
    -------
    kinetic, potential : float or numpy.ndarray
        Energies [J].
    """
    q = np.asarray(q, dtype=float)
    qd = np.asarray(qd, dtype=float)
    p = params
    d11, d12, d22, _, _ = dynamics_terms(q[0], q[1], 0.0, 0.0, p)
    kin = 0.5 * (d11 * qd[0] ** 2 + 2.0 * d12 * qd[0] * qd[1] + d22 * qd[1] ** 2)
    pot = (p.m1 * p.g * p.a1 / 2.0 * np.sin(q[0])
           + p.m2 * p.g * (p.a2 / 2.0 * np.sin(q[0] + q[1]) + p.a1 * np.sin(q[0])))
    return kin, pot


def forward_kinematics(q, params: ArmParams = ARM_NOMINAL):
    """End-effector position (section 2.2.1).

    ``x = a1 cos q1 + a2 cos(q1 + q2)``, ``y = a1 sin q1 + a2 sin(q1 + q2)``.

    Parameters
    ----------
    q : array_like, shape (2,) or (2, N)
        Joint angles [rad].
    params : ArmParams, optional
        Arm parameters (only ``a1``, ``a2`` are used).

    Returns
    -------
    x, y : float or numpy.ndarray
        Cartesian coordinates [m].
    """
    q = np.asarray(q, dtype=float)
    x = params.a1 * np.cos(q[0]) + params.a2 * np.cos(q[0] + q[1])
    y = params.a1 * np.sin(q[0]) + params.a2 * np.sin(q[0] + q[1])
    return x, y


def inverse_kinematics(x, y, params: ArmParams = ARM_NOMINAL, elbow: str = "down",
                       tol: float = 1e-12):
    """Joint angles reaching ``(x, y)`` (eqs. 2.4, 2.5).

    ``q2 = +/- arccos((x^2 + y^2 - a1^2 - a2^2) / (2 a1 a2))`` and
    ``q1 = atan2(y, x) - atan2(a2 sin q2, a1 + a2 cos q2)``. The thesis writes
    ``tan^-1`` of the quotients; the two-argument ``atan2`` is used instead so
    that every quadrant is handled.

    Parameters
    ----------
    x, y : float or numpy.ndarray
        Target position [m].
    params : ArmParams, optional
        Arm parameters (only ``a1``, ``a2`` are used).
    elbow : {'down', 'up'}
        ``'down'`` selects ``q2 = +arccos(...)`` in ``[0, pi]``, the principal
        value of eq. (2.4) (elbow below the base-to-tool line when the arm
        reaches along +x); ``'up'`` selects ``q2 = -arccos(...)``.
    tol : float, optional
        Amount by which ``|cos q2|`` may exceed 1 through round-off before
        the target is declared unreachable.

    Returns
    -------
    q1, q2 : float or numpy.ndarray
        Joint angles [rad].

    Raises
    ------
    ValueError
        If ``elbow`` is invalid or a target lies outside the workspace.
    """
    if elbow not in ("down", "up"):
        raise ValueError(f"elbow must be 'down' or 'up', got {elbow!r}")
    a1, a2 = params.a1, params.a2
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    c2 = (x ** 2 + y ** 2 - a1 ** 2 - a2 ** 2) / (2.0 * a1 * a2)
    if np.any(np.abs(c2) > 1.0 + tol):
        raise ValueError("target outside the reachable workspace "
                         f"{abs(a1 - a2)} <= r <= {a1 + a2} m")
    q2 = np.arccos(np.clip(c2, -1.0, 1.0))
    if elbow == "up":
        q2 = -q2
    q1 = np.arctan2(y, x) - np.arctan2(a2 * np.sin(q2), a1 + a2 * np.cos(q2))
    if q1.ndim == 0:
        return float(q1), float(q2)
    return q1, q2


def jacobian(q, params: ArmParams = ARM_NOMINAL) -> np.ndarray:
    """Planar linear-velocity Jacobian ``J_v`` of eq. (2.8) without the zero row.

    Parameters
    ----------
    q : array_like, shape (2,)
        Joint angles [rad].
    params : ArmParams, optional
        Arm parameters.

    Returns
    -------
    numpy.ndarray, shape (2, 2)
        ``[[dx/dq1, dx/dq2], [dy/dq1, dy/dq2]]``.
    """
    q1, q2 = float(q[0]), float(q[1])
    a1, a2 = params.a1, params.a2
    s1, c1 = math.sin(q1), math.cos(q1)
    s12, c12 = math.sin(q1 + q2), math.cos(q1 + q2)
    return np.array([[-a1 * s1 - a2 * s12, -a2 * s12],
                     [a1 * c1 + a2 * c12, a2 * c12]])
