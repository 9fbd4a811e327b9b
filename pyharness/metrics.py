"""Tracking metrics of the arm scenarios (Table 4.1 and section 3.2).

Everything is computed from sampled signals with NumPy; the hold and move
phases are those of the pick-and-place reference itself
(:func:`pyharness.reference.trajectory.phase_masks`), with the trajectory
parameters taken from the run's parameter values (``ref_offset``,
``ref_amplitude``, ``ref_startTime``, ``ref_holdTime``, ``ref_moveTime``,
``ref_blendTime``).

Definitions (per motor, error ``e(t) = |ref(t) - actual(t)|`` in rad)
--------------------------------------------------------------------
steady-state error in hold phases (Table 4.1 "horizontal part")
    For each complete hold, the mean of ``e`` over the last ``fraction``
    (default one half) of the hold, after the transient of the preceding
    move has settled; then the mean over all complete holds.
steady-state error in move phases (Table 4.1 "vertical part")
    The same over the constant-velocity cruise of each complete move (the
    move without its two blends, where a steady tracking lag exists): the
    mean of ``e`` over the last ``fraction`` of the cruise, averaged over moves.
    Also per direction (``ss_move_up``: moves from ``ref_offset`` towards
    ``ref_offset + ref_amplitude``, ``ss_move_down``: back), since gravity makes
    them differ (a PD arm lags more on the way up than down, computed torque
    removes that offset), and each move's mean signed error.
RMS error
    ``sqrt(integral(e^2 dt) / duration)`` over the whole record (trapezoids).
peak error after the disturbance
    ``max e(t)`` for ``t >= dist_startTime``; ``None`` without a disturbance
    (no ``dist_startTime`` or all ``dist_tau*`` zero) or with no samples after it.
recovery time
    Time from ``dist_startTime`` until ``e`` enters the band ``|e| <= band``
    and stays there to the end of the record; 0 when it never leaves it;
    ``None`` when it is still outside at the end. Default band: 2 % of
    ``|ref_amplitude|`` (the usual 2 % settling criterion, applied to the size
    of a move).

A phase is complete when its nominal end lies within the record; a phase
cut off by the end of the record is not used.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from .reference.trajectory import PickAndPlace, phase_masks

__all__ = [
    "failure_kind",
    "GROWTH_FACTOR",
    "Phase",
    "MotorMetrics",
    "TrackingMetrics",
    "trajectory_from_parameters",
    "phases",
    "steady_state_errors",
    "rms_error",
    "peak_after",
    "recovery_time",
    "motor_metrics",
    "tracking_metrics",
    "TRAJECTORY_PARAMETERS",
]

TRAJECTORY_PARAMETERS = {"offset": "ref_offset", "amplitude": "ref_amplitude",
                         "startTime": "ref_startTime", "holdTime": "ref_holdTime",
                         "moveTime": "ref_moveTime", "blendTime": "ref_blendTime"}
"""PickAndPlace field -> scenario parameter name."""


@dataclass(frozen=True)
class Phase:
    """One hold or move phase of the reference.

    Attributes
    ----------
    kind : str
        ``"hold"`` or ``"move"``.
    start, end : float
        Nominal boundaries [s].
    window : tuple of float
        ``(begin, end)`` of the steady-state window [s].
    complete : bool
        Whether the phase ends within the record.
    direction : str or None
        Moves: ``"up"`` (from ``offset`` towards ``offset + amplitude``) or
        ``"down"``; None for holds.
    """

    kind: str
    start: float
    end: float
    window: tuple
    complete: bool
    direction: str | None = None


@dataclass
class MotorMetrics:
    """Metrics of one motor; see the module docstring for definitions."""

    ss_hold: float | None
    ss_move: float | None
    rms: float
    peak_after_disturbance: float | None
    recovery_time: float | None
    band: float | None
    hold_phases: list = field(default_factory=list)
    move_phases: list = field(default_factory=list)
    ss_move_up: float | None = None
    ss_move_down: float | None = None

    def as_dict(self):
        """Plain ``dict`` (JSON-ready)."""
        return {"ss_hold": self.ss_hold, "ss_move": self.ss_move,
                "ss_move_up": self.ss_move_up, "ss_move_down": self.ss_move_down,
                "rms": self.rms,
                "peak_after_disturbance": self.peak_after_disturbance,
                "recovery_time": self.recovery_time, "band": self.band,
                "hold_phases": self.hold_phases, "move_phases": self.move_phases}


@dataclass
class TrackingMetrics:
    """Metrics of every motor of a run.

    Attributes
    ----------
    motors : dict of str to MotorMetrics
        Keyed by the actual-angle signal name (``qm1``, ``qm2``).
    disturbance_start : float or None
    definition : str
    """

    motors: dict
    disturbance_start: float | None
    definition: str = ("ss_* = mean |ref - actual| over the last half of each complete "
                       "hold / move cruise, averaged over phases (ss_move_up/_down: over "
                       "the moves of one direction); rms over the record; peak = worst "
                       "|e| and recovery (into |e| <= band) after dist_startTime")

    def as_dict(self):
        """Plain ``dict`` (JSON-ready)."""
        return {"disturbance_start": self.disturbance_start, "definition": self.definition,
                "motors": {k: m.as_dict() for k, m in self.motors.items()}}


def trajectory_from_parameters(parameters):
    """Build the reference from a run's parameter values.

    Parameters
    ----------
    parameters : mapping
        Must hold the six ``ref_*`` values of :data:`TRAJECTORY_PARAMETERS`.

    Returns
    -------
    PickAndPlace

    Raises
    ------
    KeyError
        Naming every missing ``ref_*`` parameter.
    """
    missing = [p for p in TRAJECTORY_PARAMETERS.values() if p not in parameters]
    if missing:
        raise KeyError(f"trajectory parameters missing: {', '.join(missing)}")
    return PickAndPlace(**{f: float(parameters[p]) for f, p in TRAJECTORY_PARAMETERS.items()})


def phases(t, ref: PickAndPlace, fraction=0.5):
    """The reference's hold and move phases over a time vector.

    Parameters
    ----------
    t : array_like
        Sample times, increasing [s].
    ref : PickAndPlace
    fraction : float
        Share of each hold (of each move's cruise) used as steady-state window.

    Returns
    -------
    list of (Phase, numpy.ndarray)
        Each phase with the boolean mask of its window samples.
    """
    if not 0 < fraction <= 1:
        raise ValueError(f"fraction must be in (0, 1], got {fraction!r}")
    t = np.asarray(t, dtype=float)
    seg = phase_masks(t, ref)["segment"]
    H, T, b, P = ref.holdTime, ref.moveTime, ref.blendTime, ref.period
    dt = float(np.median(np.diff(t))) if len(t) > 1 else 0.0
    tol = 0.5 * dt + 1e-12 * max(1.0, abs(t[-1]))
    seg_offset = {0: 0.0, 1: H, 2: H + T, 3: 2 * H + T}
    out = []
    # contiguous runs of one segment value are one phase
    edges = np.flatnonzero(np.diff(seg)) + 1
    for lo, hi in zip(np.r_[0, edges], np.r_[edges, len(seg)]):
        s = int(seg[lo])
        if s == -1:
            start, end, kind = float(t[0]), ref.startTime, "hold"
        else:
            mid = 0.5 * (t[lo] + t[hi - 1])
            k = math.floor((mid - ref.startTime) / P)
            start = ref.startTime + k * P + seg_offset[s]
            kind = "hold" if s in (0, 2) else "move"
            end = start + (H if kind == "hold" else T)
        if kind == "hold":
            w0, w1 = end - fraction * (end - start), end
        else:
            c0, c1 = start + b, end - b
            w0, w1 = c1 - fraction * (c1 - c0), c1
        complete = end <= t[-1] + tol
        run = np.zeros(len(t), dtype=bool)
        run[lo:hi] = True
        mask = run & (t >= w0 - 1e-12) & (t <= w1 + 1e-12)
        direction = None
        if kind == "move":  # segment 1 leaves the offset, segment 3 returns to it
            direction = "up" if (s == 1) == (ref.amplitude >= 0) else "down"
        out.append((Phase(kind, float(start), float(end), (float(w0), float(w1)),
                          bool(complete), direction), mask))
    return out


def steady_state_errors(t, err, ref: PickAndPlace, fraction=0.5):
    """Steady-state errors in hold and in move phases.

    Parameters
    ----------
    t : array_like
    err : array_like
        ``ref - actual`` (sign ignored).
    ref : PickAndPlace
    fraction : float

    Returns
    -------
    ss_hold, ss_move : float or None
        Means over complete phases (``None`` if there is none).
    hold_phases, move_phases : list of dict
        ``start``, ``end``, ``window``, ``error`` (mean ``|err|``) and
        ``signed_error`` (mean ``err``) of each phase used; moves also
        ``direction`` (``"up"``/``"down"``).
    """
    signed = np.asarray(err, dtype=float)
    e = np.abs(signed)
    per = {"hold": [], "move": []}
    for ph, mask in phases(t, ref, fraction):
        if ph.complete and mask.any() and ph.end > ph.start:
            row = {"start": ph.start, "end": ph.end, "window": list(ph.window),
                   "error": float(np.mean(e[mask])),
                   "signed_error": float(np.mean(signed[mask]))}
            if ph.kind == "move":
                row["direction"] = ph.direction
            per[ph.kind].append(row)

    def avg(lst):
        return float(np.mean([p["error"] for p in lst])) if lst else None
    return avg(per["hold"]), avg(per["move"]), per["hold"], per["move"]


def rms_error(t, err):
    """Time-weighted RMS of ``err`` (trapezoidal rule).

    Parameters
    ----------
    t, err : array_like

    Returns
    -------
    float
    """
    t = np.asarray(t, dtype=float)
    e2 = np.asarray(err, dtype=float) ** 2
    if len(t) < 2 or t[-1] == t[0]:
        return float(np.sqrt(np.mean(e2)))
    return float(np.sqrt(np.trapezoid(e2, t) / (t[-1] - t[0])))


def peak_after(t, err, t0):
    """Largest ``|err|`` at ``t >= t0``, or ``None`` if no sample is there."""
    t = np.asarray(t, dtype=float)
    sel = t >= t0
    return float(np.max(np.abs(np.asarray(err)[sel]))) if sel.any() else None


def recovery_time(t, err, t0, band):
    """Time after ``t0`` until ``|err|`` stays within ``band`` to the end.

    Parameters
    ----------
    t, err : array_like
    t0 : float
        Disturbance start [s].
    band : float
        Half-width of the band, > 0.

    Returns
    -------
    float or None
        0 if it never leaves the band, ``None`` if it is outside at the end.
    """
    if not band > 0:
        raise ValueError(f"band must be > 0, got {band!r}")
    t = np.asarray(t, dtype=float)
    e = np.abs(np.asarray(err, dtype=float))
    sel = np.flatnonzero(t >= t0)
    if len(sel) == 0:
        return None
    outside = sel[e[sel] > band]
    if len(outside) == 0:
        return 0.0
    last = outside[-1]
    if last == len(t) - 1:
        return None
    # linear interpolation of the band crossing between the last sample outside and the next
    e0, e1 = e[last], e[last + 1]
    frac = (e0 - band) / (e0 - e1) if e0 != e1 else 1.0
    return float(t[last] + frac * (t[last + 1] - t[last]) - t0)


def motor_metrics(t, ref_signal, actual, ref: PickAndPlace, *, disturbance_start=None,
                  band=None, fraction=0.5):
    """All metrics of one motor.

    Parameters
    ----------
    t, ref_signal, actual : array_like
    ref : PickAndPlace
        Defines the phases (``ref_signal`` is the recorded reference).
    disturbance_start : float, optional
    band : float, optional
        Recovery band [rad]; default ``0.02 * |ref.amplitude|``.
    fraction : float

    Returns
    -------
    MotorMetrics
    """
    err = np.asarray(ref_signal, dtype=float) - np.asarray(actual, dtype=float)
    ss_h, ss_m, hp, mp = steady_state_errors(t, err, ref, fraction)
    if band is None:
        band = 0.02 * abs(ref.amplitude) or None
    peak = rec = None
    if disturbance_start is not None:
        peak = peak_after(t, err, disturbance_start)
        if band is not None:
            rec = recovery_time(t, err, disturbance_start, band)
    def by_direction(d):
        e = [p["error"] for p in mp if p.get("direction") == d]
        return float(np.mean(e)) if e else None
    return MotorMetrics(ss_h, ss_m, rms_error(t, err), peak, rec, band, hp, mp,
                        by_direction("up"), by_direction("down"))


def tracking_metrics(t, signals, parameters, *, motors=(("qm1_ref", "qm1"),
                                                        ("qm2_ref", "qm2")),
                     band=None, fraction=0.5):
    """Metrics of every motor of an arm run.

    Parameters
    ----------
    t : array_like
    signals : mapping of str to array_like
    parameters : mapping
        The run's parameter values (trajectory and disturbance).
    motors : sequence of (str, str)
        ``(reference signal, actual signal)`` pairs.
    band : float, optional
    fraction : float

    Returns
    -------
    TrackingMetrics
    """
    ref = trajectory_from_parameters(parameters)
    taus = [float(v) for k, v in parameters.items() if k.startswith("dist_tau")]
    t_d = parameters.get("dist_startTime")
    t_d = float(t_d) if t_d is not None and any(x != 0 for x in taus) else None
    out = {}
    for r, a in motors:
        if r in signals and a in signals:
            out[a] = motor_metrics(t, signals[r], signals[a], ref, disturbance_start=t_d,
                                   band=band, fraction=fraction)
    return TrackingMetrics(out, t_d)


# ------------------------------------------------------------ failed runs

GROWTH_FACTOR = 10.0
"""A failed run diverged when a recorded signal's largest magnitude over the last quarter of
its samples is this many times its largest magnitude over the first half (or became inf/NaN):
an exponential e^(lambda t) that ran for T gives e^(lambda T / 2)."""


def failure_kind(t, signals, *, factor=GROWTH_FACTOR, min_samples=8, what="recorded signal"):
    """Whether a run that failed was diverging (its signals growing) or stopped in bounds.

    Parameters
    ----------
    t : array_like
        Times recorded until the failure.
    signals : mapping of str to array_like
        The signals recorded until then.
    factor : float
        Growth that counts as diverging.
    min_samples : int
        Fewer samples than this cannot be judged (``unknown``).
    what : str
        What the signals are, in ``detail`` ("recorded signal", "state").

    Returns
    -------
    kind : {"diverged", "solver", "unknown"}
        ``diverged``: a signal that still changes at the end grew ``factor`` times or
        became inf/NaN (an unstable closed loop; a signal constant over the last quarter
        or zero over the first half, such as a step input, is not judged); ``solver``: every signal stayed within ``factor`` times
        its earlier range (the solver or the model gave up on a bounded run);
        ``unknown``: fewer than 8 samples.
    detail : str
        The signal that grew most, how far, and over what time.
    """
    t = np.asarray(t, dtype=float)
    n = len(t)
    if n < max(min_samples, 2):
        return "unknown", f"only {n} samples recorded before the failure: cannot tell " \
                          f"whether the states were growing"
    w = max(2, n // 4)
    worst, worst_growth = None, 0.0
    for name, y in signals.items():
        y = np.asarray(y, dtype=float)
        if len(y) != n:
            continue
        last, before = y[-w:], y[:n // 2]
        if not np.all(np.isfinite(last)):
            return "diverged", (f"{name} became {'NaN' if np.any(np.isnan(last)) else 'inf'} "
                                f"by t = {t[-1]:.6g} s")
        peak_last = float(np.max(np.abs(last)))
        if float(np.ptp(last)) <= 1e-9 * max(1.0, peak_last):
            continue  # constant at the end: an input switched on, a held value
        peak_before = float(np.max(np.abs(before[np.isfinite(before)]), initial=0.0))
        if peak_before == 0.0:
            continue  # zero until then: an input switched on later, not a state
        growth = peak_last / peak_before
        if worst is None or growth > worst_growth:
            worst, worst_growth = (name, peak_before, peak_last), growth
    if worst is None:
        return "unknown", f"no {what} to judge the states by"
    name, before, last = worst
    span = f"{t[-w]:.6g} to {t[-1]:.6g} s"
    first = f"until {t[n // 2 - 1]:.6g} s"
    if worst_growth >= factor:
        return "diverged", (f"|{name}| grew from at most {before:.3g} {first} to {last:.3g} "
                            f"from {span} ({worst_growth:.3g} times)")
    return "solver", (f"no {what} was growing (largest: |{name}| {last:.3g} from "
                      f"{span} against {before:.3g} {first})")
