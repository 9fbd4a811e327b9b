"""Root-locus PD design for the armature-controlled DC motor (Appendix B).

The design follows the thesis step by step:

1. Settling time (2 % criterion) ``ts = 4 / (zeta * wn)`` and peak overshoot
   ``PO = exp(-pi zeta / sqrt(1 - zeta**2))`` give ``zeta`` and ``wn``
   (eqs. B.3, B.4).
2. The design point is ``S_D = -zeta wn + j wn sqrt(1 - zeta**2)`` (B.5).
3. A real zero ``(s + a)`` is placed so that the angle condition of
   ``(s + a) L(s)`` holds at ``S_D`` (B.2), with ``L(s)`` the open-loop motor
   transfer function of eq. (2.30).
4. The gain ``K`` follows from the magnitude condition ``|K (S_D + a) L(S_D)| = 1``
   and the PD controller is ``K (s + a) = Kp + Kd s`` with ``Kp = K a``,
   ``Kd = K``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

__all__ = ["PDDesign", "design_pd", "motor_transfer_function"]


@dataclass(frozen=True)
class PDDesign:
    """Result of :func:`design_pd`.

    Attributes
    ----------
    Kp : float
        Proportional gain ``K * a`` [V/rad].
    Kd : float
        Derivative gain ``K`` [V s/rad].
    zero : float
        Zero location ``a`` of the compensator ``(s + a)``; the zero is at
        ``s = -a`` [1/s].
    K : float
        Root-locus gain at which the locus of ``(s + a) L(s)`` passes through
        the design point.
    damping_ratio : float
        Damping ratio used for the design point.
    natural_frequency : float
        Undamped natural frequency ``wn`` [rad/s].
    design_point : complex
        Upper-half-plane design pole ``S_D``.
    open_loop_poles : numpy.ndarray
        Poles of ``L(s)`` sorted by decreasing real part.
    closed_loop_poles : numpy.ndarray
        Roots of ``den(s) + K (s + a) num(s)`` sorted by decreasing real part.
    num : numpy.ndarray
        Numerator coefficients of ``L(s)`` (highest power first).
    den : numpy.ndarray
        Denominator coefficients of ``L(s)`` (highest power first).
    """

    Kp: float
    Kd: float
    zero: float
    K: float
    damping_ratio: float
    natural_frequency: float
    design_point: complex
    open_loop_poles: np.ndarray
    closed_loop_poles: np.ndarray
    num: np.ndarray
    den: np.ndarray


def _check_positive(**values: float) -> None:
    for name, value in values.items():
        if not (isinstance(value, (int, float, np.floating, np.integer))
                and math.isfinite(value) and value > 0):
            raise ValueError(f"{name} must be a positive finite number, got {value!r}")


def motor_transfer_function(R, L, Kb, Km, Jm, Bm):
    """Open-loop transfer function ``theta_m(s) / V(s)`` of the DC motor.

    Implements eq. (2.30) / (A.9) with no load:
    ``L(s) = Km / ((L s + R)(Jm s**2 + Bm s) + Kb Km s)``.

    Parameters
    ----------
    R : float
        Armature resistance [Ohm].
    L : float
        Armature inductance [H].
    Kb : float
        Back-EMF constant [V s/rad].
    Km : float
        Torque constant [N m/A].
    Jm : float
        Rotor inertia [kg m^2].
    Bm : float
        Viscous damping of the rotor [N m s/rad].

    Returns
    -------
    num : numpy.ndarray
        ``[Km]``.
    den : numpy.ndarray
        ``[L Jm, L Bm + R Jm, R Bm + Kb Km, 0]`` (highest power first).

    Raises
    ------
    ValueError
        If any parameter is not a positive finite number.

    Examples
    --------
    >>> num, den = motor_transfer_function(3.5, 1.3e-3, 0.047, 0.047, 3.3e-6, 1e-4)
    >>> den[:3]  # eq. (3.2): 429e-11, 1168e-8, 0.002559
    array([4.290e-09, 1.168e-05, 2.559e-03])
    """
    _check_positive(R=R, L=L, Kb=Kb, Km=Km, Jm=Jm, Bm=Bm)
    num = np.array([float(Km)])
    den = np.array([L * Jm, L * Bm + R * Jm, R * Bm + Kb * Km, 0.0])
    return num, den


def _sorted_roots(coeffs) -> np.ndarray:
    r = np.roots(coeffs)
    # Deterministic order (decreasing real part, then imaginary part) so that
    # callers can index the poles.
    return r[np.lexsort((-r.imag, -r.real))]


def design_pd(R, L, Kb, Km, Jm, Bm, settling_time=0.02, overshoot=1e-4,
              damping_ratio=None) -> PDDesign:
    """Design a PD position controller for the DC motor by the root-locus method.

    Parameters
    ----------
    R, L, Kb, Km, Jm, Bm : float
        Motor parameters, see :func:`motor_transfer_function`. All must be
        positive.
    settling_time : float, optional
        Required 2 % settling time ``ts`` [s]; ``zeta * wn = 4 / ts``.
        Default 0.02 s (section 3.1).
    overshoot : float, optional
        Required peak overshoot as a fraction (``0 < overshoot < 1``), used in
        ``PO = exp(-pi zeta / sqrt(1 - zeta**2))``. Default 1e-4 (section 3.1).
    damping_ratio : float, optional
        Override for the damping ratio (``0 < damping_ratio < 1``). When
        given, ``overshoot`` is not used for ``zeta``. The thesis rounds the
        exact value 0.94646 to 0.95 (eq. B.7); pass ``damping_ratio=0.95`` to
        reproduce its design point ``S_D = -200 + j65.74`` (eq. B.9).

    Returns
    -------
    PDDesign
        Gains, zero, root-locus gain, design point and pole sets.

    Raises
    ------
    ValueError
        If a motor parameter or ``settling_time`` is not positive, if
        ``overshoot`` or ``damping_ratio`` is outside ``(0, 1)``, or if the
        angle condition can only be met with a zero in the right half plane.

    Notes
    -----
    With the nominal motor (R = 3.5, L = 1.3e-3, Kb = Km = 0.047,
    Jm = 3.3e-6, Bm = 1e-4) and ``damping_ratio=0.95`` the result is
    ``a = 273.153`` (thesis: 273.14), ``K = Kd = 0.034399`` (thesis: 0.0345)
    and ``Kp = 9.3961`` (thesis: 9.42, which is the product of the rounded
    values 0.0345 * 273.14). The closed-loop poles are
    ``-200 +/- 65.737j`` and ``-2322.6``. With the exact damping ratio
    (0.94646) one gets ``S_D = -200 + 68.22j``, ``a = 274.96``,
    ``Kp = 9.4666``, ``Kd = 0.034429``.

    The thesis prints the open-loop poles as ``0, -0.2403e3, 2.4823e3``; the
    last one is a sign slip: the denominator has only positive coefficients,
    so the electrical pole is ``-2.4823e3`` (a right-half-plane pole would
    make the motor unstable in speed, contradicting the steady speed of
    18.3 rad/s reported in section 2.6).

    Examples
    --------
    >>> d = design_pd(3.5, 1.3e-3, 0.047, 0.047, 3.3e-6, 1e-4, damping_ratio=0.95)
    >>> round(d.zero, 2), round(d.Kd, 4)
    (273.15, 0.0344)
    """
    _check_positive(R=R, L=L, Kb=Kb, Km=Km, Jm=Jm, Bm=Bm,
                    settling_time=settling_time)
    if damping_ratio is None:
        if not (isinstance(overshoot, (int, float, np.floating))
                and 0.0 < overshoot < 1.0):
            raise ValueError(f"overshoot must satisfy 0 < overshoot < 1, got {overshoot!r}")
        # Inverse of eq. (B.4).
        lnpo = math.log(overshoot)
        zeta = -lnpo / math.sqrt(math.pi ** 2 + lnpo ** 2)
    else:
        if not (isinstance(damping_ratio, (int, float, np.floating))
                and 0.0 < damping_ratio < 1.0):
            raise ValueError(
                f"damping_ratio must satisfy 0 < damping_ratio < 1, got {damping_ratio!r}")
        zeta = float(damping_ratio)

    sigma = 4.0 / settling_time                 # eq. (B.3): zeta*wn = 4/ts
    wn = sigma / zeta
    wd = wn * math.sqrt(1.0 - zeta ** 2)
    sd = complex(-sigma, wd)                    # eq. (B.5)

    num, den = motor_transfer_function(R, L, Kb, Km, Jm, Bm)
    L_sd = complex(np.polyval(num, sd) / np.polyval(den, sd))

    # Angle condition: arg(S_D + a) + arg L(S_D) = 180 deg (mod 360).
    phi_zero = math.pi - float(np.angle(L_sd))
    phi_zero = math.remainder(phi_zero, 2.0 * math.pi)
    if not (0.0 < phi_zero < math.pi):
        raise ValueError(
            "no real compensator zero satisfies the angle condition at the design "
            f"point {sd}; the required zero angle is {math.degrees(phi_zero):.2f} deg")
    # S_D + a has imaginary part wd and must point at angle phi_zero.
    a = -sd.real + wd / math.tan(phi_zero)
    if a <= 0.0:
        raise ValueError(
            f"the angle condition places the zero in the right half plane (a = {a:.4g}); "
            "the specifications cannot be met by a minimum-phase PD controller")

    K = float(1.0 / abs((sd + a) * L_sd))       # magnitude condition (B.2)
    cl_den = np.polyadd(den, K * np.polymul([1.0, a], num))

    return PDDesign(
        Kp=K * a,
        Kd=K,
        zero=a,
        K=K,
        damping_ratio=zeta,
        natural_frequency=wn,
        design_point=sd,
        open_loop_poles=_sorted_roots(den),
        closed_loop_poles=_sorted_roots(cl_den),
        num=num,
        den=den,
    )
