"""Closed-loop reference simulations written directly as scipy ODEs.

Two systems are covered:

* a single DC motor with a PD controller on the motor angle, and
* two geared DC motors driving the 2-DOF arm (sections 2.6, 3.1, 3.2) with
  PD control, optional computed-torque disturbance rejection (eqs. 3.6-3.9),
  optional feed-forward voltage (Fig. 3.10-3.12), optional joint
  disturbance torques, or in open loop on constant voltages.

Conventions for the arm system (motor ``k`` drives joint ``k`` through an
ideal gear of ratio ``r_k``):

* motor angle ``qm_k = r_k q_k``, joint torque = ``r_k`` x motor-side torque;
* rotor: ``Jm wm' = Km i - Bm wm - tau_k / r_k + tau_ct_k``, where
  ``tau_k = (M(q) qdd + h(q, qd))_k + tau_d_k`` is the torque the gear
  delivers to joint ``k`` and ``tau_d`` the external disturbance;
* computed torque (eq. 3.6/3.9): ``tau_ct_k = (D_hat(q) qdd + h_hat(q, qd))_k
  / r_k`` with ``D_hat, h_hat`` from the *estimate* arm parameters and the
  actual joint states. Since ``tau_ct`` depends on ``qdd`` the two rotor
  equations form the linear system
  ``(diag(Jm r) + diag(1/r) (M - D_hat)) qdd = Km i - Bm r qd - (h + tau_d - h_hat) / r``,
  solved at every right-hand-side evaluation;
* PD: ``u_pd = Kp (qm_ref - qm) + Kd (qm_ref' - wm)``;
* feed-forward (inverse of eq. 2.30 with the feed-forward's own motor
  parameters): ``V_ff = (L Jm/Km) ref''' + ((L Bm + R Jm)/Km) ref''
  + ((R Bm + Kb Km)/Km) ref'``;
* armature voltage ``v = u_pd + V_ff`` (closed loop) or a constant (open loop).
"""

from __future__ import annotations

from typing import Callable, Optional, Sequence

import numpy as np
from scipy.integrate import solve_ivp

from .arm import dynamics_terms
from .params import ARM_NOMINAL, GEAR_RATIOS, MOTOR_NOMINAL, ArmParams, MotorParams

__all__ = [
    "motor_pd_rhs",
    "simulate_motor_pd",
    "simulate_motor_pd_step",
    "feed_forward_voltage",
    "simulate_arm_system",
    "ARM_SIGNALS",
]

ARM_SIGNALS = ("q1", "q2", "qd1", "qd2", "qdd1", "qdd2", "qm1", "qm2", "wm1", "wm2", "i1", "i2",
               "qm1_ref", "qm2_ref", "v1", "v2", "u_pd1", "u_pd2", "v_ff1", "v_ff2",
               "tau1", "tau2", "tau_ct1", "tau_ct2", "tau_d1", "tau_d2",
               "x_ee", "y_ee")
"""Names of the signals returned by :func:`simulate_arm_system` (besides ``t``)."""

Reference = Callable[[float], Sequence[float]]


def feed_forward_voltage(params: MotorParams, dref, d2ref, d3ref):
    """Feed-forward voltage inverting the motor transfer function (2.30).

    Parameters
    ----------
    params : MotorParams
        Motor parameters assumed by the feed-forward path.
    dref, d2ref, d3ref : float or numpy.ndarray
        First three derivatives of the motor-angle reference.

    Returns
    -------
    float or numpy.ndarray
        ``(L Jm/Km) ref''' + ((L Bm + R Jm)/Km) ref'' + ((R Bm + Kb Km)/Km) ref'``.
    """
    p = params
    return (p.L * p.Jm * d3ref + (p.L * p.Bm + p.R * p.Jm) * d2ref
            + (p.R * p.Bm + p.Kb * p.Km) * dref) / p.Km


# --------------------------------------------------------------------------
# single motor
# --------------------------------------------------------------------------
def motor_pd_rhs(t, x, params: MotorParams, Kp: float, Kd: float,
                 reference: Reference, tauL=0.0, feed_forward: Optional[MotorParams] = None):
    """Right-hand side of a PD-controlled DC motor.

    Parameters
    ----------
    t : float
        Time [s].
    x : sequence of float
        State ``(i, w, theta)``.
    params : MotorParams
        Plant motor parameters.
    Kp, Kd : float
        PD gains acting on ``ref - theta`` and ``ref' - w``.
    reference : callable
        ``reference(t) -> (ref, ref', ref'', ref''')``; only the first two
        entries are used unless ``feed_forward`` is given.
    tauL : float or callable, optional
        Motor-side load torque [N m].
    feed_forward : MotorParams, optional
        Motor parameters of an added feed-forward voltage.

    Returns
    -------
    list of float
        ``[di/dt, dw/dt, dtheta/dt]``.
    """
    i, w, th = x
    r = reference(t)
    v = Kp * (r[0] - th) + Kd * (r[1] - w)
    if feed_forward is not None:
        v += feed_forward_voltage(feed_forward, r[1], r[2], r[3])
    tl = tauL(t) if callable(tauL) else tauL
    p = params
    return [(v - p.R * i - p.Kb * w) / p.L, (p.Km * i - p.Bm * w - tl) / p.Jm, w]


def simulate_motor_pd(params: MotorParams, Kp: float, Kd: float, reference: Reference,
                      t_eval, tauL=0.0, x0=(0.0, 0.0, 0.0),
                      feed_forward: Optional[MotorParams] = None,
                      method="Radau", rtol=1e-9, atol=1e-12, max_step=np.inf):
    """Simulate a PD-controlled DC motor tracking a smooth reference.

    Parameters
    ----------
    params : MotorParams
        Plant motor parameters.
    Kp, Kd : float
        PD gains.
    reference : callable
        ``reference(t) -> (ref, ref', ref'', ref''')``, e.g. a
        :class:`~pyharness.reference.trajectory.PickAndPlace`.
    t_eval : array_like
        Output times [s]; integration starts at ``t_eval[0]``.
    tauL : float or callable, optional
        Motor-side load torque [N m].
    x0 : sequence of float, optional
        Initial ``(i, w, theta)``.
    feed_forward : MotorParams, optional
        Parameters of a feed-forward path (none by default).
    method, rtol, atol, max_step
        Passed to ``solve_ivp``.

    Returns
    -------
    dict of numpy.ndarray
        ``t, i, w, theta, ref, v, u_pd, v_ff``.

    Raises
    ------
    RuntimeError
        If the integrator fails.
    """
    t_eval = np.asarray(t_eval, dtype=float)
    sol = solve_ivp(motor_pd_rhs, (t_eval[0], t_eval[-1]), list(x0), method=method,
                    t_eval=t_eval, args=(params, Kp, Kd, reference, tauL, feed_forward),
                    rtol=rtol, atol=atol, max_step=max_step)
    if not sol.success:
        raise RuntimeError(f"motor PD simulation failed: {sol.message}")
    i, w, th = sol.y
    refs = np.array([reference(tk) for tk in t_eval], dtype=float).T
    u_pd = Kp * (refs[0] - th) + Kd * (refs[1] - w)
    v_ff = (feed_forward_voltage(feed_forward, refs[1], refs[2], refs[3])
            if feed_forward is not None else np.zeros_like(t_eval))
    return {"t": t_eval, "i": i, "w": w, "theta": th, "ref": refs[0],
            "v": u_pd + v_ff, "u_pd": u_pd, "v_ff": v_ff}


def simulate_motor_pd_step(params: MotorParams, Kp: float, Kd: float, t_eval,
                           amplitude: float = 1.0, tauL=0.0, derivative_kick: bool = True,
                           method="Radau", rtol=1e-9, atol=1e-12):
    """Step response of the PD-controlled motor, reference step at ``t = 0``.

    Parameters
    ----------
    params : MotorParams
        Plant motor parameters.
    Kp, Kd : float
        PD gains.
    t_eval : array_like
        Output times [s], starting at 0.
    amplitude : float, optional
        Step height of the angle reference [rad].
    tauL : float or callable, optional
        Motor-side load torque [N m].
    derivative_kick : bool, optional
        ``True`` (default) applies the derivative to the error including the
        step, as in the unity-feedback loop ``K (s + a) L(s)`` of the root
        locus design: the Dirac pulse ``Kd A delta(t)`` in the voltage makes
        the current jump to ``Kd A / L`` at ``t = 0+``, which is used as the
        initial state. ``False`` applies the derivative to the measured speed
        only (reference derivative zero), giving ``Kp L / (1 + (Kp + Kd s) L)``.

    Returns
    -------
    dict of numpy.ndarray
        As :func:`simulate_motor_pd`; ``v`` and ``u_pd`` exclude the pulse.
    """
    A = float(amplitude)

    def step(t):
        return (A, 0.0, 0.0, 0.0)

    i0 = Kd * A / params.L if derivative_kick else 0.0
    return simulate_motor_pd(params, Kp, Kd, step, t_eval, tauL=tauL,
                             x0=(i0, 0.0, 0.0), method=method, rtol=rtol, atol=atol)


# --------------------------------------------------------------------------
# two motors + gears + arm
# --------------------------------------------------------------------------
def _pair(value, name):
    if value is None:
        return None
    if isinstance(value, (MotorParams, ArmParams)) or callable(value) or np.ndim(value) == 0:
        return (value, value)
    if len(value) != 2:
        raise ValueError(f"{name} must be a scalar/parameter set or a pair, got {value!r}")
    return tuple(value)


def simulate_arm_system(t_eval, *, control: str = "pd",
                        motors=MOTOR_NOMINAL, arm: ArmParams = ARM_NOMINAL,
                        gear_ratios=GEAR_RATIOS, Kp=None, Kd=None, references=None,
                        computed_torque: Optional[ArmParams] = None,
                        feed_forward=None, disturbance: Optional[dict] = None,
                        open_loop_voltage=1.0, q0=None, qd0=(0.0, 0.0), i0=(0.0, 0.0),
                        method="Radau", rtol=1e-8, atol=1e-10, max_step=np.inf):
    """Simulate two geared DC motors driving the 2-DOF arm.

    Parameters
    ----------
    t_eval : array_like
        Output times [s]; integration starts at ``t_eval[0]``.
    control : {'pd', 'open_loop'}
        PD control of the motor angles, or constant voltages.
    motors : MotorParams or pair of MotorParams
        Plant motor parameters (shoulder, elbow).
    arm : ArmParams
        Plant arm parameters.
    gear_ratios : pair of float
        ``(r1, r2)``, motor angle = ``r`` x joint angle.
    Kp, Kd : float or pair of float
        PD gains (required for ``control='pd'``).
    references : pair of callables
        Motor-angle references ``ref_k(t) -> (y, y', y'', y''')`` (required
        for ``control='pd'``; optional for open loop, then only reported).
    computed_torque : ArmParams, optional
        Estimate parameters of the computed-torque term; ``None`` disables it.
    feed_forward : MotorParams or pair, optional
        Motor parameters assumed by the feed-forward voltage; ``None``
        disables it.
    disturbance : dict, optional
        ``{'start_time': t0, 'tau': (tau_d1, tau_d2)}``: constant joint
        torques [N m] added to the joint load for ``t >= t0``.
    open_loop_voltage : float or pair of float, optional
        Armature voltages for ``control='open_loop'`` [V].
    q0 : pair of float, optional
        Initial joint angles; default ``ref_k(t0)[0] / r_k`` when references
        are given, else zeros.
    qd0, i0 : pair of float, optional
        Initial joint speeds [rad/s] and currents [A].
    method, rtol, atol, max_step
        Passed to ``solve_ivp``; use an implicit method (electrical poles
        near -2.5e3 1/s).

    Returns
    -------
    dict of numpy.ndarray
        ``t`` and every name in :data:`ARM_SIGNALS` on ``t_eval``
        (``qm*_ref`` is NaN without references).

    Raises
    ------
    ValueError
        For an unknown ``control`` or missing PD gains/references.
    RuntimeError
        If the integrator fails.
    """
    if control not in ("pd", "open_loop"):
        raise ValueError(f"control must be 'pd' or 'open_loop', got {control!r}")
    mot = _pair(motors, "motors")
    r = tuple(float(v) for v in _pair(gear_ratios, "gear_ratios"))
    # A single callable is used for both motors.
    refs = _pair(references, "references")
    if control == "pd":
        if Kp is None or Kd is None:
            raise ValueError("Kp and Kd are required for control='pd'")
        if refs is None:
            raise ValueError("references are required for control='pd'")
        kp = tuple(float(v) for v in _pair(Kp, "Kp"))
        kd = tuple(float(v) for v in _pair(Kd, "Kd"))
        v_ol = (0.0, 0.0)
    else:
        kp = kd = (0.0, 0.0)
        v_ol = tuple(float(v) for v in _pair(open_loop_voltage, "open_loop_voltage"))
    ff = _pair(feed_forward, "feed_forward") if control == "pd" else None
    est = computed_torque
    if disturbance is not None:
        d_t0 = float(disturbance["start_time"])
        d_tau = tuple(float(v) for v in disturbance["tau"])
    else:
        d_t0, d_tau = np.inf, (0.0, 0.0)

    t_eval = np.asarray(t_eval, dtype=float)
    if q0 is None:
        q0 = ((refs[0](t_eval[0])[0] / r[0], refs[1](t_eval[0])[0] / r[1])
              if refs is not None else (0.0, 0.0))
    x0 = [i0[0], i0[1], r[0] * q0[0], r[1] * q0[1], r[0] * qd0[0], r[1] * qd0[1]]

    m1, m2 = mot
    r1, r2 = r

    def evaluate(t, x):
        i1, i2, qm1, qm2, wm1, wm2 = x
        q1, q2, qd1, qd2 = qm1 / r1, qm2 / r2, wm1 / r1, wm2 / r2
        if refs is not None:
            y1 = refs[0](t)
            y2 = refs[1](t)
        else:
            y1 = y2 = (np.nan, 0.0, 0.0, 0.0)
        if control == "pd":
            u1 = kp[0] * (y1[0] - qm1) + kd[0] * (y1[1] - wm1)
            u2 = kp[1] * (y2[0] - qm2) + kd[1] * (y2[1] - wm2)
            if ff is not None:
                f1 = feed_forward_voltage(ff[0], y1[1], y1[2], y1[3])
                f2 = feed_forward_voltage(ff[1], y2[1], y2[2], y2[3])
            else:
                f1 = f2 = 0.0
            v1, v2 = u1 + f1, u2 + f2
        else:
            u1 = u2 = f1 = f2 = 0.0
            v1, v2 = v_ol
        td1, td2 = d_tau if t >= d_t0 else (0.0, 0.0)
        d11, d12, d22, h1, h2 = dynamics_terms(q1, q2, qd1, qd2, arm)
        if est is not None:
            e11, e12, e22, eh1, eh2 = dynamics_terms(q1, q2, qd1, qd2, est)
        else:
            e11 = e12 = e22 = eh1 = eh2 = 0.0
        # Stacked rotor equations A qdd = b (see module docstring).
        a11 = m1.Jm * r1 + (d11 - e11) / r1
        a12 = (d12 - e12) / r1
        a21 = (d12 - e12) / r2
        a22 = m2.Jm * r2 + (d22 - e22) / r2
        b1 = m1.Km * i1 - m1.Bm * wm1 - (h1 + td1 - eh1) / r1
        b2 = m2.Km * i2 - m2.Bm * wm2 - (h2 + td2 - eh2) / r2
        det = a11 * a22 - a12 * a21
        qdd1 = (a22 * b1 - a12 * b2) / det
        qdd2 = (a11 * b2 - a21 * b1) / det
        di1 = (v1 - m1.R * i1 - m1.Kb * wm1) / m1.L
        di2 = (v2 - m2.R * i2 - m2.Kb * wm2) / m2.L
        dx = [di1, di2, wm1, wm2, r1 * qdd1, r2 * qdd2]
        extra = (q1, q2, qd1, qd2, qdd1, qdd2, y1[0], y2[0], v1, v2, u1, u2, f1, f2,
                 d11 * qdd1 + d12 * qdd2 + h1 + td1, d12 * qdd1 + d22 * qdd2 + h2 + td2,
                 (e11 * qdd1 + e12 * qdd2 + eh1) / r1, (e12 * qdd1 + e22 * qdd2 + eh2) / r2,
                 td1, td2)
        return dx, extra

    def rhs(t, x):
        return evaluate(t, x)[0]

    sol = solve_ivp(rhs, (t_eval[0], t_eval[-1]), x0, method=method, t_eval=t_eval,
                    rtol=rtol, atol=atol, max_step=max_step)
    if not sol.success:
        raise RuntimeError(f"arm system simulation failed: {sol.message}")

    names = ("q1", "q2", "qd1", "qd2", "qdd1", "qdd2", "qm1_ref", "qm2_ref", "v1", "v2", "u_pd1",
             "u_pd2", "v_ff1", "v_ff2", "tau1", "tau2", "tau_ct1", "tau_ct2",
             "tau_d1", "tau_d2")
    rows = np.array([evaluate(tk, xk)[1] for tk, xk in zip(sol.t, sol.y.T)], dtype=float)
    out = {"t": sol.t}
    out.update({n: rows[:, k] for k, n in enumerate(names)})
    out.update({"i1": sol.y[0], "i2": sol.y[1], "qm1": sol.y[2], "qm2": sol.y[3],
                "wm1": sol.y[4], "wm2": sol.y[5]})
    out["x_ee"] = arm.a1 * np.cos(out["q1"]) + arm.a2 * np.cos(out["q1"] + out["q2"])
    out["y_ee"] = arm.a1 * np.sin(out["q1"]) + arm.a2 * np.sin(out["q1"] + out["q2"])
    return out
