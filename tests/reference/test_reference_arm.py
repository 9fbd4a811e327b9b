"""2-DOF arm reference against independent peers.

Peers: the Robotics Toolbox for Python (recursive Newton-Euler on a DH
model) and a sympy Euler-Lagrange derivation from the thesis's energies
(2.18, 2.24, 2.19, 2.25).
"""

import numpy as np
import pytest
import sympy as sp
from scipy.integrate import solve_ivp

from pyharness.reference.arm import (energy, forward_dynamics, forward_kinematics,
                                     h_vector, inverse_dynamics, inverse_kinematics,
                                     jacobian, mass_matrix)
from pyharness.reference.params import ARM_ACCURATE, ARM_NOMINAL, ArmParams

# Different link inertias so that an I1/I2 mix-up cannot go unnoticed.
ARM_ODD = ArmParams(a1=0.31, a2=0.17, m1=1.4, m2=0.6, I1=0.05, I2=0.012)
ARMS = [ARM_NOMINAL, ARM_ACCURATE, ARM_ODD]


def _states(n, seed):
    rng = np.random.default_rng(seed)
    return (rng.uniform(-np.pi, np.pi, (n, 2)), rng.normal(0, 3, (n, 2)),
            rng.normal(0, 10, (n, 2)))


# ---------------------------------------------------------------- RTB peer
def _rtb_robot(p: ArmParams):
    rtb = pytest.importorskip("roboticstoolbox")
    # Standard DH (Table 2.2): link frame at the distal joint, so the centre
    # of mass at the link middle is at r = (-a/2, 0, 0). I is the inertia
    # about the centre of mass; only Izz matters for planar motion. Motor
    # inertia, gearing and friction of the toolbox are switched off.
    links = [rtb.RevoluteDH(a=a, m=m, r=[-a / 2, 0, 0], I=[0, 0, I, 0, 0, 0],
                            Jm=0, G=1, B=0, Tc=[0, 0])
             for a, m, I in ((p.a1, p.m1, p.I1), (p.a2, p.m2, p.I2))]
    # Potential m g y (eqs. 2.19, 2.25): gravity acceleration along -y.
    return rtb.DHRobot(links, gravity=[0, -p.g, 0])


@pytest.mark.parametrize("p", ARMS)
def test_inverse_dynamics_vs_rtb_rne(p):
    robot = _rtb_robot(p)
    Q, QD, QDD = _states(25, 3)
    for q, qd, qdd in zip(Q, QD, QDD):
        tau_ref = robot.rne(q, qd, qdd)
        tau = inverse_dynamics(q, qd, qdd, p)
        # Both are exact rigid-body dynamics; only round-off differs
        # (torques are O(10) N m).
        np.testing.assert_allclose(tau, tau_ref, rtol=1e-10, atol=1e-10)


@pytest.mark.parametrize("p", ARMS)
def test_mass_matrix_and_gravity_vs_rtb(p):
    robot = _rtb_robot(p)
    Q, _, _ = _states(10, 4)
    for q in Q:
        np.testing.assert_allclose(mass_matrix(q, p), robot.inertia(q), rtol=1e-10,
                                   atol=1e-12)
        np.testing.assert_allclose(h_vector(q, [0, 0], p), robot.gravload(q),
                                   rtol=1e-10, atol=1e-12)


# -------------------------------------------------------------- sympy peer
@pytest.fixture(scope="module")
def lagrangian_model():
    t = sp.symbols("t")
    a1, a2, m1, m2, I1, I2, g = sp.symbols("a1 a2 m1 m2 I1 I2 g", positive=True)
    q1, q2 = sp.Function("q1")(t), sp.Function("q2")(t)
    qd1, qd2 = q1.diff(t), q2.diff(t)
    s1, c1 = sp.sin(q1), sp.cos(q1)
    s12, c12 = sp.sin(q1 + q2), sp.cos(q1 + q2)
    # (2.18) with rho ABC (A^2+B^2)/12 = I1; (2.24) likewise with I2.
    K1 = m1 * a1 ** 2 / 8 * qd1 ** 2 + I1 / 2 * qd1 ** 2
    vx = -(a2 / 2 * s12 + a1 * s1) * qd1 - a2 / 2 * s12 * qd2
    vy = (a2 / 2 * c12 + a1 * c1) * qd1 + a2 / 2 * c12 * qd2
    K2 = m2 / 2 * (vx ** 2 + vy ** 2) + I2 / 2 * (qd1 + qd2) ** 2
    P = m1 * g * a1 / 2 * s1 + m2 * g * (a2 / 2 * s12 + a1 * s1)      # (2.19)+(2.25)
    Lg = K1 + K2 - P
    tau = [sp.diff(Lg.diff(qd), t) - Lg.diff(q) for q, qd in ((q1, qd1), (q2, qd2))]
    x = sp.symbols("x1 x2 xd1 xd2 xdd1 xdd2")
    subs = {q1.diff(t, 2): x[4], q2.diff(t, 2): x[5], qd1: x[2], qd2: x[3]}
    tau = [sp.simplify(ti.subs(subs).subs({q1: x[0], q2: x[1]})) for ti in tau]
    return sp.lambdify((x, (a1, a2, m1, m2, I1, I2, g)), tau, "numpy")


@pytest.mark.parametrize("p", ARMS)
def test_inverse_dynamics_vs_sympy_lagrangian(lagrangian_model, p):
    Q, QD, QDD = _states(25, 5)
    pars = (p.a1, p.a2, p.m1, p.m2, p.I1, p.I2, p.g)
    for q, qd, qdd in zip(Q, QD, QDD):
        tau_ref = np.array(lagrangian_model((*q, *qd, *qdd), pars), dtype=float)
        np.testing.assert_allclose(inverse_dynamics(q, qd, qdd, p), tau_ref,
                                   rtol=1e-10, atol=1e-10)


def test_thesis_eq_2_28_literal():
    # Eq. (2.28)/(2.29) with rho ABC (A^2+B^2)/12 = I, both links equal.
    p = ARM_NOMINAL
    q1, q2, qd1, qd2, qdd1, qdd2 = 0.3, -1.1, 0.7, -2.0, 4.0, 1.5
    a1, a2, m1, m2, I, g = p.a1, p.a2, p.m1, p.m2, p.I1, p.g
    c2, s2 = np.cos(q2), np.sin(q2)
    tau1 = ((m1 * a1 ** 2 / 4 + m2 * (a2 ** 2 / 4 + a1 ** 2 + a1 * a2 * c2) + 2 * I) * qdd1
            + (m2 * (a2 ** 2 / 4 + a1 * a2 / 2 * c2) + I) * qdd2
            - m2 * a1 * a2 * s2 * qd1 * qd2 - m2 * a1 * a2 / 2 * s2 * qd2 ** 2
            + m1 * g * a1 / 2 * np.cos(q1) + m2 * g * (a2 / 2 * np.cos(q1 + q2) + a1 * np.cos(q1)))
    tau2 = ((m2 * (a2 ** 2 / 4 + a1 * a2 / 2 * c2) + I) * qdd1 + (a2 ** 2 / 4 * m2 + I) * qdd2
            + m2 * a1 * a2 / 2 * s2 * qd1 ** 2 + m2 * g * a2 / 2 * np.cos(q1 + q2))
    np.testing.assert_allclose(inverse_dynamics([q1, q2], [qd1, qd2], [qdd1, qdd2], p),
                               [tau1, tau2], rtol=1e-13)


# ---------------------------------------------------------- properties
@pytest.mark.parametrize("p", ARMS)
def test_mass_matrix_symmetric_positive_definite(p):
    Q, _, _ = _states(200, 6)
    M = mass_matrix(Q.T, p)                     # vectorised: shape (2, 2, N)
    assert M.shape == (2, 2, 200)
    np.testing.assert_array_equal(M[0, 1], M[1, 0])
    eig = np.linalg.eigvalsh(np.moveaxis(M, -1, 0))
    assert np.all(eig > 0)
    # Smallest eigenvalue is bounded below by I2-ish terms; a sign error in
    # the cos(q2) coupling would make some configurations indefinite.
    assert eig.min() > 0.5 * min(p.I1, p.I2)


@pytest.mark.parametrize("p", ARMS)
def test_forward_dynamics_inverts_inverse_dynamics(p):
    Q, QD, QDD = _states(50, 7)
    tau = inverse_dynamics(Q.T, QD.T, QDD.T, p)
    np.testing.assert_allclose(forward_dynamics(Q.T, QD.T, tau, p), QDD.T, rtol=1e-9,
                               atol=1e-9)


def _independent_energy(q, qd, p):
    """Energy from link velocities (2.13, 2.21) and inertias, not from M(q)."""
    q1, q2 = q
    w1, w2 = qd
    v1sq = (p.a1 / 2 * w1) ** 2
    vx = -(p.a2 / 2 * np.sin(q1 + q2) + p.a1 * np.sin(q1)) * w1 - p.a2 / 2 * np.sin(q1 + q2) * w2
    vy = (p.a2 / 2 * np.cos(q1 + q2) + p.a1 * np.cos(q1)) * w1 + p.a2 / 2 * np.cos(q1 + q2) * w2
    K = 0.5 * p.m1 * v1sq + 0.5 * p.I1 * w1 ** 2 + 0.5 * p.m2 * (vx ** 2 + vy ** 2) \
        + 0.5 * p.I2 * (w1 + w2) ** 2
    yc1 = p.a1 / 2 * np.sin(q1)
    yc2 = p.a1 * np.sin(q1) + p.a2 / 2 * np.sin(q1 + q2)
    return K + p.g * (p.m1 * yc1 + p.m2 * yc2)


@pytest.mark.parametrize("p", [ARM_NOMINAL, ARM_ODD])
def test_energy_conservation_unactuated(p):
    def rhs(t, x):
        return np.concatenate([x[2:], forward_dynamics(x[:2], x[2:], [0.0, 0.0], p)])

    x0 = [0.4, -0.8, 1.5, -2.0]
    t = np.linspace(0.0, 3.0, 301)
    sol = solve_ivp(rhs, (0, 3.0), x0, method="DOP853", t_eval=t, rtol=1e-11, atol=1e-12)
    assert sol.success
    E = _independent_energy(sol.y[:2], sol.y[2:], p)
    kin, pot = energy(sol.y[:2], sol.y[2:], p)
    np.testing.assert_allclose(kin + pot, E, rtol=1e-12, atol=1e-12)
    # The motion swings through large angles (kinetic energy varies by O(1) J);
    # with rtol 1e-11 the drift stays far below 1e-8 J, whereas a wrong
    # Coriolis term produces drifts of order 1e-2 J.
    assert np.ptp(kin) > 0.1
    assert np.max(np.abs(E - E[0])) < 1e-8


def test_forward_kinematics_matches_dh_product():
    p = ARM_ODD

    def A(theta, a):
        c, s = np.cos(theta), np.sin(theta)
        return np.array([[c, -s, 0, a * c], [s, c, 0, a * s], [0, 0, 1, 0], [0, 0, 0, 1]])

    for q in _states(20, 8)[0]:
        T = A(q[0], p.a1) @ A(q[1], p.a2)           # eqs. (2.1)-(2.3)
        x, y = forward_kinematics(q, p)
        assert (x, y) == pytest.approx((T[0, 3], T[1, 3]), abs=1e-15)


@pytest.mark.parametrize("elbow,sign", [("down", 1.0), ("up", -1.0)])
def test_kinematics_round_trip(elbow, sign):
    p = ARM_NOMINAL
    rng = np.random.default_rng(9)
    q1 = rng.uniform(-np.pi, np.pi, 200)
    q2 = sign * rng.uniform(0.05, np.pi - 0.05, 200)     # away from singularities
    x, y = forward_kinematics(np.array([q1, q2]), p)
    r1, r2 = inverse_kinematics(x, y, p, elbow=elbow)
    np.testing.assert_allclose(r2, q2, atol=1e-9)
    # atan2 gives q1 in (-pi, pi]; compare on the circle.
    np.testing.assert_allclose(np.angle(np.exp(1j * (r1 - q1))), 0.0, atol=1e-9)
    xx, yy = forward_kinematics(np.array([r1, r2]), p)
    np.testing.assert_allclose(np.hypot(xx - x, yy - y), 0.0, atol=1e-12)


def test_inverse_kinematics_quadrants_and_scalar():
    p = ARM_NOMINAL
    # Target behind the base (x < 0): a one-argument arctan would be off by pi.
    q1, q2 = inverse_kinematics(-0.2, -0.1, p)
    assert isinstance(q1, float)
    assert forward_kinematics([q1, q2], p) == pytest.approx((-0.2, -0.1), abs=1e-12)
    assert q2 > 0
    # Elbow-down reaching along +x puts the elbow below the x axis.
    q1, q2 = inverse_kinematics(0.3, 0.0, p, elbow="down")
    assert p.a1 * np.sin(q1) < 0


def test_inverse_kinematics_errors():
    with pytest.raises(ValueError, match="workspace"):
        inverse_kinematics(0.5, 0.0, ARM_NOMINAL)          # beyond a1 + a2 = 0.4
    with pytest.raises(ValueError, match="workspace"):
        inverse_kinematics(0.05, 0.0, ARM_NOMINAL)         # inside |a1 - a2| = 0.1
    with pytest.raises(ValueError, match="elbow"):
        inverse_kinematics(0.3, 0.0, ARM_NOMINAL, elbow="left")


def test_jacobian_vs_finite_differences():
    p = ARM_ODD
    h = 1e-6
    for q in _states(10, 10)[0]:
        J = jacobian(q, p)
        for k in range(2):
            dq = np.zeros(2)
            dq[k] = h
            xp = np.array(forward_kinematics(q + dq, p))
            xm = np.array(forward_kinematics(q - dq, p))
            # Central differences: O(h^2 a) = 1e-13 truncation, 1e-10 round-off.
            np.testing.assert_allclose(J[:, k], (xp - xm) / (2 * h), atol=1e-8)
        # Singular exactly when sin(q2) = 0 (section 2.2.3).
        assert np.linalg.det(J) == pytest.approx(p.a1 * p.a2 * np.sin(q[1]), abs=1e-14)


def test_thesis_parameter_sets():
    def key(p):
        return (p.a1, p.a2, p.m1, p.m2)

    assert key(ARM_NOMINAL) == (0.25, 0.15, 1.95, 0.93)
    assert key(ARM_ACCURATE) == (0.35, 0.30, 2.3, 1.2)
    # Table 2.1's 0.980 for link 2 is taken as a slip for 0.0980 (Appendix C).
    assert ARM_NOMINAL.I1 == ARM_NOMINAL.I2 == 0.098
    assert ARM_NOMINAL.g == 9.81
