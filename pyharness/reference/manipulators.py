"""Reference models of the n-joint manipulators (ArmTracking.Manipulators), built on the
Robotics Toolbox for Python: the toolbox's own PUMA 560, and ``DHRobot`` objects typed here
from the numbers the Modelica models cite (the SCARA, the thesis's planar arm), plus the
joint-space pick-and-place closed loops (PD per joint, computed torque) as scipy ODEs on the
toolbox's forward dynamics ``accel``.

Nothing here reads the Modelica sources: a wrong number in a Modelica robot makes the
comparison fail.
"""

from __future__ import annotations

import numpy as np
from scipy.integrate import solve_ivp

from .trajectory import PickAndPlace

__all__ = ["puma560", "scara", "planar2r", "ROBOTS", "scaled_masses", "scaled_body",
           "links_only", "line_reference", "simulate_joint_space", "simulate_ctc_ffc"]


def puma560():
    """roboticstoolbox.models.DH.Puma560 (Corke and Armstrong-Helouvry 1994)."""
    import roboticstoolbox as rtb
    return rtb.models.DH.Puma560()


def scara():
    """The SCARA of Manipulators.Robots.Scara: the toolbox's Cobra600 kinematics (which has
    no dynamics) and the assumed link, motor and friction values of that model's
    documentation."""
    from roboticstoolbox import DHRobot, PrismaticDH, RevoluteDH
    links = [
        RevoluteDH(d=0.387, a=0.325, alpha=0.0, m=8.0, r=[-0.1625, 0, 0],
                   I=[0.0064, 0.07362, 0.07362, 0, 0, 0], Jm=3e-5, G=80.0, B=1e-4,
                   Tc=[0.05, -0.05]),
        RevoluteDH(d=0.0, a=0.275, alpha=np.pi, m=5.0, r=[-0.1375, 0, 0],
                   I=[0.004, 0.03351, 0.03351, 0, 0, 0], Jm=3e-5, G=50.0, B=1e-4,
                   Tc=[0.03, -0.03]),
        PrismaticDH(theta=0.0, a=0.0, alpha=0.0, m=1.0, r=[0, 0, -0.1],
                    I=[0.003433, 0.003433, 0.0002, 0, 0, 0], Jm=1e-5, G=314.159, B=2e-5,
                    Tc=[0.005, -0.005]),
        RevoluteDH(d=0.0, a=0.0, alpha=0.0, m=0.5, r=[0, 0, 0],
                   I=[0.0002, 0.0002, 0.0004, 0, 0, 0], Jm=1e-5, G=30.0, B=5e-5,
                   Tc=[0.01, -0.01]),
    ]
    return DHRobot(links, name="SCARA (Cobra600 kinematics)")


def planar2r(b=(0.0, 0.0)):
    """The thesis's arm (Table 2.1: a = 0.25, 0.15 m; m = 1.95, 0.93 kg; I33 = 0.098 kg m^2,
    centres of mass at mid-link) as a DHRobot, gravity along -y, joint viscous friction b."""
    from roboticstoolbox import DHRobot, RevoluteDH
    a1, a2, m1, m2, I1, I2 = 0.25, 0.15, 1.95, 0.93, 0.098, 0.098
    links = [RevoluteDH(a=a1, m=m1, r=[-a1 / 2, 0, 0], I=[0, 0, I1, 0, 0, 0], Jm=0, G=1, B=b[0]),
             RevoluteDH(a=a2, m=m2, r=[-a2 / 2, 0, 0], I=[0, 0, I2, 0, 0, 0], Jm=0, G=1, B=b[1])]
    robot = DHRobot(links, name="Planar2R")
    robot.gravity = [0, -9.81, 0]
    return robot


ROBOTS = {"puma560": puma560, "scara": scara, "planar2r": planar2r}


def scaled_masses(robot, ratio):
    """``robot`` with every link mass and inertia tensor multiplied by ``ratio`` (a fresh,
    never evaluated toolbox model: its C copy of the parameters is made at the first rne)."""
    for link in robot.links:
        link.m = link.m * ratio
        link.I = link.I * ratio
    return robot


def scaled_body(robot, mass_ratio, length_ratio):
    """``robot`` with every link mass times ``mass_ratio`` and every length (DH d and a, the
    offset of a prismatic joint, the centres of mass) times ``length_ratio``; the inertia
    tensors scale as a body scaled geometrically, by mass_ratio length_ratio^2 (a fresh,
    never evaluated toolbox model, as for :func:`scaled_masses`)."""
    for link in robot.links:
        link.m = link.m * mass_ratio
        link.I = link.I * (mass_ratio * length_ratio ** 2)
        link.r = link.r * length_ratio
        link.a = link.a * length_ratio
        if link.isrevolute:
            link.d = link.d * length_ratio
        else:
            link.offset = link.offset * length_ratio
    return robot


def line_reference(robot, q_start, delta, mask, holdTime, moveTime, blendTime):
    """Joint reference of a straight end-effector line: from the pose of ``q_start`` the
    position moves by ``delta`` and back with the pick-and-place profile of the path
    parameter, the orientation kept. The toolbox's ``fkine``, ``jacob0`` and ``jacob0_dot``
    give q by Newton iterations on the task rows of ``mask`` (from the previous solution),
    qd = J^-1 v and qdd = J^-1 (a - dJ/dt qd).

    Returns
    -------
    callable
        tt -> (q, qd, qdd, p): joint coordinates, velocities, accelerations and the reference
        end-effector position.
    """
    path = PickAndPlace(offset=0.0, amplitude=1.0, startTime=0.0, holdTime=holdTime,
                        moveTime=moveTime, blendTime=blendTime)
    rows = np.asarray(mask, bool)
    T0 = robot.fkine(np.asarray(q_start, float)).A
    delta = np.asarray(delta, float)
    last = {"q": np.asarray(q_start, float)}

    def reference(tt):
        s, ds, d2s, _ = (float(v) for v in path.evaluate(float(tt)))
        p = T0[:3, 3] + s * delta
        q = last["q"].copy()
        for _ in range(50):
            T = robot.fkine(q).A
            e = np.r_[p - T[:3, 3], 0.5 * sum(np.cross(T[:3, k], T0[:3, k]) for k in range(3))]
            if np.max(np.abs(e[rows])) < 1e-13:
                break
            q = q + np.linalg.solve(robot.jacob0(q)[rows], e[rows])
        else:
            raise RuntimeError(f"line reference: no inverse kinematics at t = {tt}")
        last["q"] = q
        J = robot.jacob0(q)[rows]
        qd = np.linalg.solve(J, np.r_[ds * delta, np.zeros(3)][rows])
        bias = robot.jacob0_dot(q, qd) @ qd
        qdd = np.linalg.solve(J, (np.r_[d2s * delta, np.zeros(3)] - bias)[rows])
        return q, qd, qdd, p
    return reference


def simulate_joint_space(robot, t, *, offset, amplitude, holdTime, moveTime, blendTime,
                         control, Kp, Kd, controller=None, dist_tau=None, dist_startTime=0.0,
                         rtol=1e-10, atol=1e-12, reference=None):
    """Joint-space pick-and-place of ``robot`` from rest on ``offset``.

    Parameters
    ----------
    robot : roboticstoolbox.DHRobot
        Plant (its friction as given: pass ``robot.nofriction()`` for no Coulomb friction).
    t : numpy.ndarray
        Output grid [s], starting at 0.
    offset, amplitude : array_like
        Per joint: first hold level and move (pick-and-place levels of
        :class:`~pyharness.reference.trajectory.PickAndPlace`, startTime 0).
    holdTime, moveTime, blendTime : float
        Common timing of the pattern.
    control : {'pd', 'ctc'}
        ``pd``: tau = Kp (q_ref - q) + Kd (qd_ref - qd) per joint;
        ``ctc``: tau = rne(q, qd, qdd_ref + Kd (qd_ref - qd) + Kp (q_ref - q)) of
        ``controller``.
    Kp, Kd : array_like
        Gains per joint.
    controller : roboticstoolbox.DHRobot, optional
        The computed torque's own model (default: the plant itself, an exact copy).
    dist_tau : array_like, optional
        Disturbance torque (force) step per joint, added to the controller's from
        ``dist_startTime`` on (default none).
    reference : callable, optional
        tt -> (q_ref, qd_ref, qdd_ref, ...) in place of the pick-and-place of ``offset`` and
        ``amplitude`` (``offset`` is still the start; ``amplitude`` is then unused), e.g.
        :func:`line_reference`.

    Returns
    -------
    dict
        ``q``, ``q_ref``, ``e``, ``tau`` (the controller's; each len(t) x n) and ``p_ee``
        (len(t) x 3).
    """
    n = robot.n
    if reference is None:
        reference = _references(offset, amplitude, holdTime, moveTime, blendTime)
    Kp, Kd = np.asarray(Kp, float), np.asarray(Kd, float)
    model = robot if controller is None else controller
    if control not in ("pd", "ctc"):
        raise ValueError(f"control must be 'pd' or 'ctc', got {control!r}")

    def torque(tt, q, qd):
        qr, qdr, qddr = reference(tt)[:3]
        if control == "pd":
            return Kp * (qr - q) + Kd * (qdr - qd)
        return model.rne(q, qd, qddr + Kd * (qdr - qd) + Kp * (qr - q))

    dist = np.zeros(n) if dist_tau is None else np.asarray(dist_tau, float)

    def rhs(tt, x, disturbed):
        q, qd = x[:n], x[n:]
        return np.r_[qd, robot.accel(q, qd, torque(tt, q, qd) + (dist if disturbed else 0.0))]

    x0 = np.r_[np.asarray(offset, float), np.zeros(n)]
    X = _integrate(rhs, x0, t, holdTime, moveTime, blendTime,
                   None if dist_tau is None else dist_startTime, rtol, atol)
    Q, QD = X[:, :n], X[:, n:]
    q_ref = np.array([reference(tt)[0] for tt in t])
    tau = np.array([torque(tt, q, qd) for tt, q, qd in zip(t, Q, QD)])
    p_ee = np.array([robot.fkine(q).t for q in Q])
    return {"q": Q, "q_ref": q_ref, "e": q_ref - Q, "tau": tau, "p_ee": p_ee}


def links_only(robot):
    """``robot`` without its rotors: motor inertias and all friction zero (the computed torque
    of the links alone; a fresh, never evaluated toolbox model)."""
    robot = robot.nofriction(coulomb=True, viscous=True)
    for link in robot.links:
        link.Jm = 0.0
    return robot


def simulate_ctc_ffc(robot, t, *, offset, amplitude, holdTime, moveTime, blendTime, R, L, K,
                     Kp_m, Kd_m, links, ffc, dist_tau=None, dist_startTime=0.0,
                     rtol=1e-10, atol=1e-12):
    """Joint-space pick-and-place of ``robot`` driven by DC motors under PD on the motor
    angles, the computed torque of the links and the motors' feed-forward (eq 3.10 per
    motor), from rest on ``offset`` with zero armature currents.

    The plant is ``robot`` (its rotors' Jm and B in the toolbox's rne) with the armature
    circuits L_j di_j/dt + R_j i_j = v_j - K_j G_j qd_j and joint torques G_j K_j i_j; the
    gear ratios G_j are the robot's. The drives' torque is G K i + rne_links(q, qd, qdd_ref),
    ``links`` being the controller's model of the links (:func:`links_only`); the voltage is
    v = Kp_m (G q_ref - G q) + Kd_m (G qd_ref - G qd) + the feed-forward of the motor
    angle G q_ref with ``ffc`` = dict(R, L, K, Jm, B) (the controller's motor copies):
    (L Jm d3 + (L B + R Jm) d2 + (R B + K^2) d1)/K.

    Returns
    -------
    dict
        ``q``, ``q_ref``, ``e``, ``tau`` (drives: motors plus computed torque), ``tau_ctc``,
        ``v``, ``i_a`` (each len(t) x n) and ``p_ee`` (len(t) x 3).
    """
    n = robot.n
    reference = _references(offset, amplitude, holdTime, moveTime, blendTime)
    G = np.array([link.G for link in robot.links], float)
    R, L, K = (np.asarray(a, float) for a in (R, L, K))
    Kp_m, Kd_m = np.asarray(Kp_m, float), np.asarray(Kd_m, float)
    fR, fL, fK, fJ, fB = (np.asarray(ffc[k], float) for k in ("R", "L", "K", "Jm", "B"))
    dist = np.zeros(n) if dist_tau is None else np.asarray(dist_tau, float)

    def drives(tt, q, qd, i):
        qr, qdr, qddr, qdddr = reference(tt)
        v = (Kp_m * G * (qr - q) + Kd_m * G * (qdr - qd)
             + G * ((fL * fJ / fK) * qdddr + ((fL * fB + fR * fJ) / fK) * qddr
                    + ((fR * fB + fK * fK) / fK) * qdr))
        tau_ctc = links.rne(q, qd, qddr)
        return v, tau_ctc, G * K * i + tau_ctc

    def rhs(tt, x, disturbed):
        q, qd, i = x[:n], x[n:2 * n], x[2 * n:]
        v, _, tau = drives(tt, q, qd, i)
        qdd = robot.accel(q, qd, tau + (dist if disturbed else 0.0))
        return np.r_[qd, qdd, (v - R * i - K * G * qd) / L]

    x0 = np.r_[np.asarray(offset, float), np.zeros(2 * n)]
    X = _integrate(rhs, x0, t, holdTime, moveTime, blendTime,
                   None if dist_tau is None else dist_startTime, rtol, atol)
    Q, QD, I = X[:, :n], X[:, n:2 * n], X[:, 2 * n:]
    q_ref = np.array([reference(tt)[0] for tt in t])
    parts = [drives(tt, q, qd, i) for tt, q, qd, i in zip(t, Q, QD, I)]
    return {"q": Q, "q_ref": q_ref, "e": q_ref - Q, "tau": np.array([p[2] for p in parts]),
            "tau_ctc": np.array([p[1] for p in parts]), "v": np.array([p[0] for p in parts]),
            "i_a": I, "p_ee": np.array([robot.fkine(q).t for q in Q])}


def _references(offset, amplitude, holdTime, moveTime, blendTime):
    """tt -> (q_ref, qd_ref, qdd_ref, qddd_ref) of the per-joint pick-and-place patterns."""
    refs = [PickAndPlace(offset=float(o), amplitude=float(a), startTime=0.0, holdTime=holdTime,
                         moveTime=moveTime, blendTime=blendTime)
            for o, a in zip(offset, amplitude)]

    def reference(tt):
        y = np.array([r.evaluate(tt) for r in refs], dtype=float)  # n x 4
        return y[:, 0], y[:, 1], y[:, 2], y[:, 3]
    return reference


def _integrate(rhs, x0, t, holdTime, moveTime, blendTime, dist_startTime, rtol, atol,
               method="DOP853"):
    """solve_ivp of rhs(t, x, disturbed) on the grid t, phase by phase: the reference's phases
    switch at known times, and the solver never steps across a switch of the (C3) profile's
    formula nor across the disturbance step at dist_startTime (None: no disturbance)."""
    period = 2 * (holdTime + moveTime)
    marks = [0.0]
    k = 0
    while marks[-1] < t[-1]:
        base = k * period
        for d in (holdTime, holdTime + blendTime, holdTime + moveTime - blendTime,
                  holdTime + moveTime, 2 * holdTime + moveTime,
                  2 * holdTime + moveTime + blendTime, period - blendTime, period):
            if min(base + d, t[-1]) > marks[-1]:
                marks.append(min(base + d, t[-1]))
        k += 1
    if dist_startTime is not None and 0.0 < dist_startTime < t[-1]:
        marks = sorted(set(marks) | {float(dist_startTime)})
    x = np.asarray(x0, float)
    X = np.empty((len(t), len(x)))
    for a, b in zip(marks[:-1], marks[1:]):
        sel = (t >= a) & (t <= b)
        grid = np.union1d(t[sel], [b])          # always end on b: the next segment starts there
        disturbed = dist_startTime is not None and 0.5 * (a + b) >= dist_startTime
        sol = solve_ivp(rhs, (a, b), x, t_eval=grid, method=method, rtol=rtol, atol=atol,
                        args=(disturbed,))
        if not sol.success:
            raise RuntimeError(f"reference integration failed on [{a}, {b}]: {sol.message}")
        keep = np.isin(grid, t[sel])
        X[sel] = sol.y[:, keep].T
        x = sol.y[:, -1]
    return X
