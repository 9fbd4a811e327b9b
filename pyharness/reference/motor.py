"""Reference equations of the armature-controlled DC motor (section 2.5, App. A).

State vector ``x = (i, w, theta)``:

* ``L di/dt = V - R i - Kb w``          (A.1, A.3)
* ``Jm dw/dt = Km i - Bm w - tauL``     (A.2, A.4; ``tauL`` is the load torque
  already referred to the motor shaft, i.e. ``tau_joint / r``)
* ``dtheta/dt = w``
"""

from __future__ import annotations

from typing import Callable, Union

import numpy as np
from scipy import signal
from scipy.integrate import solve_ivp

from .params import MotorParams

__all__ = [
    "motor_rhs",
    "motor_jacobian",
    "simulate_motor",
    "steady_state",
    "no_load_steady_state",
    "transfer_function",
    "transfer_function_step_response",
]

Signal = Union[float, Callable[[float], float]]


def motor_rhs(t, x, params: MotorParams, V: Signal, tauL: Signal = 0.0):
    """Right-hand side of the DC motor ODE.

    Parameters
    ----------
    t : float
        Time [s].
    x : sequence of float
        State ``(i, w, theta)``: current [A], speed [rad/s], angle [rad].
    params : MotorParams
        Motor parameters.
    V : float or callable
        Armature voltage [V], constant or ``V(t)``.
    tauL : float or callable, optional
        Motor-side load torque [N m], constant or ``tauL(t)``.

    Returns
    -------
    list of float
        ``[di/dt, dw/dt, dtheta/dt]``.
    """
    i, w = x[0], x[1]
    v = V(t) if callable(V) else V
    tl = tauL(t) if callable(tauL) else tauL
    p = params
    return [(v - p.R * i - p.Kb * w) / p.L,
            (p.Km * i - p.Bm * w - tl) / p.Jm,
            w]


def motor_jacobian(params: MotorParams) -> np.ndarray:
    """Constant Jacobian ``d(motor_rhs)/dx`` (the ODE is linear in the state).

    Parameters
    ----------
    params : MotorParams
        Motor parameters.

    Returns
    -------
    numpy.ndarray
        3x3 matrix.
    """
    p = params
    return np.array([[-p.R / p.L, -p.Kb / p.L, 0.0],
                     [p.Km / p.Jm, -p.Bm / p.Jm, 0.0],
                     [0.0, 1.0, 0.0]])


def simulate_motor(params: MotorParams, V: Signal, t_eval, tauL: Signal = 0.0,
                   x0=(0.0, 0.0, 0.0), method="Radau", rtol=1e-10, atol=1e-12,
                   max_step=np.inf):
    """Simulate the DC motor with ``scipy.integrate.solve_ivp``.

    Parameters
    ----------
    params : MotorParams
        Motor parameters.
    V : float or callable
        Armature voltage [V].
    t_eval : array_like
        Output times [s], increasing; integration runs from ``t_eval[0]``.
    tauL : float or callable, optional
        Motor-side load torque [N m].
    x0 : sequence of float, optional
        Initial state ``(i, w, theta)``.
    method : str, optional
        Implicit solver; the electrical pole near -2.5e3 1/s makes the
        problem stiff compared with the mechanical time constants.
    rtol, atol : float, optional
        Solver tolerances.
    max_step : float, optional
        Maximum step; set it below the width of short pulses in ``V`` or
        ``tauL`` so the solver cannot step over them.

    Returns
    -------
    dict of numpy.ndarray
        ``t``, ``i``, ``w``, ``theta``, ``V``, ``tauL`` and the motor torque
        ``tau_m = Km i``.

    Raises
    ------
    RuntimeError
        If the integrator fails.
    """
    t_eval = np.asarray(t_eval, dtype=float)
    jac = motor_jacobian(params)
    sol = solve_ivp(motor_rhs, (t_eval[0], t_eval[-1]), list(x0), method=method,
                    t_eval=t_eval, args=(params, V, tauL), rtol=rtol, atol=atol,
                    jac=jac, max_step=max_step)
    if not sol.success:
        raise RuntimeError(f"motor simulation failed: {sol.message}")
    i, w, th = sol.y
    v = np.array([V(tk) for tk in t_eval]) if callable(V) else np.full_like(t_eval, V)
    tl = (np.array([tauL(tk) for tk in t_eval]) if callable(tauL)
          else np.full_like(t_eval, tauL))
    return {"t": t_eval, "i": i, "w": w, "theta": th, "V": v, "tauL": tl,
            "tau_m": params.Km * i}


def steady_state(params: MotorParams, V: float, tauL: float = 0.0):
    """Steady speed and current for constant voltage and load.

    From ``0 = V - R i - Kb w`` and ``0 = Km i - Bm w - tauL``:
    ``w = (Km V - R tauL) / (R Bm + Kb Km)``, ``i = (Bm w + tauL) / Km``.

    Parameters
    ----------
    params : MotorParams
        Motor parameters.
    V : float
        Armature voltage [V].
    tauL : float, optional
        Motor-side load torque [N m].

    Returns
    -------
    w : float
        Speed [rad/s].
    i : float
        Current [A].
    """
    p = params
    w = (p.Km * V - p.R * tauL) / (p.R * p.Bm + p.Kb * p.Km)
    i = (p.Bm * w + tauL) / p.Km
    return w, i


def no_load_steady_state(params: MotorParams, V: float = 1.0):
    """No-load steady speed ``Km V / (R Bm + Kb Km)`` and current ``Bm w / Km``.

    With the nominal motor and 1 V this is 18.37 rad/s and 0.0391 A
    (section 2.6 reports about 18.3 rad/s and 0.04 A).

    Parameters
    ----------
    params : MotorParams
        Motor parameters.
    V : float, optional
        Armature voltage [V].

    Returns
    -------
    w : float
        Speed [rad/s].
    i : float
        Current [A].
    """
    return steady_state(params, V, 0.0)


def transfer_function(params: MotorParams, output: str = "theta"):
    """No-load transfer function from armature voltage to an output.

    Built by polynomial products of the factors in eq. (A.9) rather than
    from expanded coefficients.

    Parameters
    ----------
    params : MotorParams
        Motor parameters.
    output : {'theta', 'w', 'i'}
        ``theta/V = Km / ((Ls+R)(Jm s^2 + Bm s) + Kb Km s)``,
        ``w/V = Km / ((Ls+R)(Jm s + Bm) + Kb Km)``,
        ``i/V = (Jm s + Bm) / ((Ls+R)(Jm s + Bm) + Kb Km)``.

    Returns
    -------
    num, den : numpy.ndarray
        Polynomial coefficients, highest power first.

    Raises
    ------
    ValueError
        For an unknown ``output``.
    """
    p = params
    elec = np.array([p.L, p.R])
    mech_w = np.array([p.Jm, p.Bm])
    den_w = np.polyadd(np.polymul(elec, mech_w), [p.Kb * p.Km])
    if output == "theta":
        return np.array([p.Km]), np.polymul(den_w, [1.0, 0.0])
    if output == "w":
        return np.array([p.Km]), den_w
    if output == "i":
        return mech_w, den_w
    raise ValueError(f"output must be 'theta', 'w' or 'i', got {output!r}")


def transfer_function_step_response(params: MotorParams, t, V: float = 1.0,
                                    output: str = "theta"):
    """Step response of :func:`transfer_function` from zero initial state.

    Parameters
    ----------
    params : MotorParams
        Motor parameters.
    t : array_like
        Times [s] starting at 0.
    V : float, optional
        Step height [V].
    output : {'theta', 'w', 'i'}
        Output signal.

    Returns
    -------
    numpy.ndarray
        Response at ``t``.
    """
    num, den = transfer_function(params, output)
    _, y = signal.step(signal.lti(num, den), T=np.asarray(t, dtype=float))
    return V * y
