"""Pick-and-place reference trajectory.

Specification (shared with the Modelica implementation; parameter names are
kept identical to the Modelica ones on purpose):

* Before ``startTime`` the output holds at ``offset``.
* From ``startTime`` the output is periodic with period
  ``2 (holdTime + moveTime)``: hold at ``offset`` for ``holdTime``, move up to
  ``offset + amplitude`` over ``moveTime``, hold for ``holdTime``, move down
  over ``moveTime``.
* A move of size ``dA`` has a constant-velocity cruise ``v = dA / (moveTime -
  blendTime)`` with a blend of length ``blendTime`` (``0 < blendTime <
  moveTime / 2``) at each end. During the blend-in the velocity is
  ``v s(tau)``, ``s(tau) = 6 tau^5 - 15 tau^4 + 10 tau^3``, ``tau = elapsed /
  blendTime``, and the position is ``theta0 + v blendTime (tau^6 - 3 tau^5 +
  2.5 tau^4)``; the blend-out mirrors it in time.

Because ``s'`` and ``s''`` vanish at ``tau = 0`` and ``tau = 1``, the position
and its first three derivatives are continuous everywhere.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

__all__ = ["PickAndPlace", "pick_and_place", "phase_masks"]


def _check(offset, amplitude, startTime, holdTime, moveTime, blendTime):
    for name, val in (("offset", offset), ("amplitude", amplitude),
                      ("startTime", startTime), ("holdTime", holdTime),
                      ("moveTime", moveTime), ("blendTime", blendTime)):
        if not math.isfinite(val):
            raise ValueError(f"{name} must be finite, got {val!r}")
    if holdTime < 0:
        raise ValueError(f"holdTime must be >= 0, got {holdTime!r}")
    if moveTime <= 0:
        raise ValueError(f"moveTime must be > 0, got {moveTime!r}")
    if not (0 < blendTime < moveTime / 2):
        raise ValueError(
            f"blendTime must satisfy 0 < blendTime < moveTime/2, got {blendTime!r}")


@dataclass(frozen=True)
class PickAndPlace:
    """Periodic pick-and-place reference with quintic-velocity blends.

    Parameters
    ----------
    offset : float
        Lower level.
    amplitude : float
        Step between the levels (may be negative).
    startTime : float
        Time at which the first low hold begins [s].
    holdTime : float
        Duration of each hold [s], ``>= 0``.
    moveTime : float
        Duration of each move [s], ``> 0``.
    blendTime : float
        Duration of each velocity blend [s], ``0 < blendTime < moveTime/2``.

    Raises
    ------
    ValueError
        If the timing parameters are inconsistent.

    Examples
    --------
    >>> ref = PickAndPlace(offset=0.0, amplitude=1.0, startTime=0.0,
    ...                    holdTime=0.5, moveTime=0.5, blendTime=0.1)
    >>> y, dy, d2y, d3y = ref([0.25, 0.75, 1.25])
    >>> y.round(3).tolist()
    [0.0, 0.5, 1.0]
    """

    offset: float
    amplitude: float
    startTime: float
    holdTime: float
    moveTime: float
    blendTime: float

    def __post_init__(self):
        _check(self.offset, self.amplitude, self.startTime, self.holdTime,
               self.moveTime, self.blendTime)

    @property
    def period(self) -> float:
        """Period ``2 (holdTime + moveTime)`` [s]."""
        return 2.0 * (self.holdTime + self.moveTime)

    @property
    def cruise_velocity(self) -> float:
        """Cruise speed ``amplitude / (moveTime - blendTime)`` of the up move."""
        return self.amplitude / (self.moveTime - self.blendTime)

    def __call__(self, t):
        """Evaluate ``(y, dy, d2y, d3y)`` at ``t``; see :meth:`evaluate`."""
        return self.evaluate(t)

    def evaluate(self, t):
        """Reference and its first three time derivatives.

        Parameters
        ----------
        t : float or array_like
            Time(s) [s].

        Returns
        -------
        y, dy, d2y, d3y : float or numpy.ndarray
            Same shape as ``t``; floats for scalar ``t``.
        """
        if np.ndim(t) == 0:
            return self._scalar(float(t))
        return self._vector(np.asarray(t, dtype=float))

    def phases(self, t):
        """Phase masks of ``t``; see :func:`phase_masks`."""
        return phase_masks(t, self)

    # --- implementation -------------------------------------------------
    def _segment(self, t):
        """Return (segment index, elapsed time in segment) for scalar t.

        Segments: 0 low hold, 1 move up, 2 high hold, 3 move down; -1 before
        the start.
        """
        tl = t - self.startTime
        if tl < 0.0:
            return -1, tl
        tm = math.fmod(tl, self.period)
        H, T = self.holdTime, self.moveTime
        if tm < H:
            return 0, tm
        if tm < H + T:
            return 1, tm - H
        if tm < 2 * H + T:
            return 2, tm - H - T
        return 3, tm - 2 * H - T

    def _scalar(self, t):
        seg, e = self._segment(t)
        lo, A = self.offset, self.amplitude
        if seg in (-1, 0):
            return lo, 0.0, 0.0, 0.0
        if seg == 2:
            return lo + A, 0.0, 0.0, 0.0
        start, dA = (lo, A) if seg == 1 else (lo + A, -A)
        T, b = self.moveTime, self.blendTime
        v = dA / (T - b)
        if e < b:
            u = e / b
            return (start + v * b * u ** 4 * (u * u - 3.0 * u + 2.5),
                    v * u ** 3 * (6.0 * u * u - 15.0 * u + 10.0),
                    v * 30.0 * u * u * (1.0 - u) ** 2 / b,
                    v * 60.0 * u * (1.0 - u) * (1.0 - 2.0 * u) / b ** 2)
        if e <= T - b:
            return start + v * (b / 2.0 + (e - b)), v, 0.0, 0.0
        u = (T - e) / b
        return (start + dA - v * b * u ** 4 * (u * u - 3.0 * u + 2.5),
                v * u ** 3 * (6.0 * u * u - 15.0 * u + 10.0),
                -v * 30.0 * u * u * (1.0 - u) ** 2 / b,
                v * 60.0 * u * (1.0 - u) * (1.0 - 2.0 * u) / b ** 2)

    def _vector(self, t):
        seg, e = _segments(t, self)
        lo, A = self.offset, self.amplitude
        T, b = self.moveTime, self.blendTime
        moving = (seg == 1) | (seg == 3)
        start = np.where(seg == 3, lo + A, lo)
        dA = np.where(seg == 3, -A, A)
        v = dA / (T - b)
        # Unit blend variable: elapsed/b in the blend-in, (T - elapsed)/b in
        # the blend-out, clipped to [0, 1] so the cruise gets s = 1.
        blend_out = e > T - b
        u = np.where(blend_out, (T - e) / b, e / b)
        u = np.clip(u, 0.0, 1.0)
        P = u ** 4 * (u * u - 3.0 * u + 2.5)
        s = u ** 3 * (6.0 * u * u - 15.0 * u + 10.0)
        ds = 30.0 * u * u * (1.0 - u) ** 2
        dds = 60.0 * u * (1.0 - u) * (1.0 - 2.0 * u)
        in_blend_in = e < b
        y_move = np.where(in_blend_in, start + v * b * P,
                          np.where(blend_out, start + dA - v * b * P,
                                   start + v * (b / 2.0 + (e - b))))
        sign = np.where(blend_out, -1.0, 1.0)
        y = np.where(moving, y_move, np.where(seg == 2, lo + A, lo))
        dy = np.where(moving, v * s, 0.0)
        d2y = np.where(moving, sign * v * ds / b, 0.0)
        d3y = np.where(moving, v * dds / b ** 2, 0.0)
        return y, dy, d2y, d3y


def _segments(t, ref: PickAndPlace):
    tl = t - ref.startTime
    tm = np.fmod(np.maximum(tl, 0.0), ref.period)
    H, T = ref.holdTime, ref.moveTime
    seg = np.select([tl < 0.0, tm < H, tm < H + T, tm < 2 * H + T],
                    [-1, 0, 1, 2], default=3)
    offs = np.select([seg == 1, seg == 2, seg == 3],
                     [H, H + T, 2 * H + T], default=0.0)
    return seg, np.where(seg == -1, tl, tm - offs)


def pick_and_place(t, offset, amplitude, startTime, holdTime, moveTime, blendTime):
    """Functional form of :class:`PickAndPlace`.

    Parameters
    ----------
    t : float or array_like
        Time(s) [s].
    offset, amplitude, startTime, holdTime, moveTime, blendTime : float
        See :class:`PickAndPlace`.

    Returns
    -------
    y, dy, d2y, d3y : float or numpy.ndarray
        Reference and derivatives.
    """
    return PickAndPlace(offset, amplitude, startTime, holdTime, moveTime,
                        blendTime).evaluate(t)


def phase_masks(t, ref: PickAndPlace):
    """Boolean masks of the hold and move phases of a time vector.

    Segments are half-open ``[begin, end)``. The time before ``startTime``
    counts as a (low) hold. In the thesis's wording a hold is a "horizontal
    part" and a move a "vertical part" of the response.

    Parameters
    ----------
    t : array_like
        Times [s].
    ref : PickAndPlace
        Trajectory definition.

    Returns
    -------
    dict of numpy.ndarray
        ``hold``, ``move`` (complementary), ``hold_low``, ``hold_high``,
        ``move_up``, ``move_down``, ``before_start`` and the integer array
        ``segment`` (-1 before start, 0 low hold, 1 up, 2 high hold, 3 down).
    """
    seg, _ = _segments(np.atleast_1d(np.asarray(t, dtype=float)), ref)
    return {
        "hold": (seg == -1) | (seg == 0) | (seg == 2),
        "move": (seg == 1) | (seg == 3),
        "hold_low": (seg == -1) | (seg == 0),
        "hold_high": seg == 2,
        "move_up": seg == 1,
        "move_down": seg == 3,
        "before_start": seg == -1,
        "segment": seg,
    }
