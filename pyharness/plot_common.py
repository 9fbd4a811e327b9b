"""What the figure modules share: the matplotlib backend (Agg), the colours, reading a
result back for plotting, the arm's parameters and desired path from a result's metadata,
axis finishing, the clipping of an initial transient out of the autoscale, and titles.

:mod:`pyharness.plots`, :mod:`pyharness.thesis_figures`, :mod:`pyharness.manipulator_plots`,
:mod:`pyharness.signal_plots` and :mod:`pyharness.animation` import from here, never from
each other's modules, so each of them imports on its own.
"""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (the backend must be chosen first)
import numpy as np  # noqa: E402

from .errors import PlotError  # noqa: E402

_C1, _C2 = "tab:blue", "tab:orange"


def load_result(name, results_dir="results"):
    """Read ``NAME.csv`` (or ``NAME.parquet``) and ``NAME.json`` of a run.

    Parameters
    ----------
    name : str
    results_dir : path-like

    Returns
    -------
    t : numpy.ndarray
    signals : dict of str to numpy.ndarray
    meta : dict
        The run's metadata (empty when the JSON is missing).

    Raises
    ------
    PlotError
        If neither table exists.
    """
    from .results import read_result
    d = Path(results_dir)
    csv = d / f"{name}.csv"
    if not csv.is_file() and not (d / f"{name}.parquet").is_file():
        raise PlotError(f"no result {csv} (run `pyharness run {name}`)")
    r = read_result(name, d)
    return r.time, r.signals, r.metadata


def _param(meta, *names, default=None):
    params = meta.get("parameters") or {}
    calc = meta.get("calculated_parameters") or {}
    for n in names:
        for src in (params, calc):
            if src.get(n) is not None:
                return float(src[n])
    return default


def _arm_params(meta):
    from .reference.params import ARM_NOMINAL, ArmParams
    a = ARM_NOMINAL
    return ArmParams(a1=_param(meta, "plant_a1", "arm.a1", default=a.a1),
                     a2=_param(meta, "plant_a2", "arm.a2", default=a.a2),
                     m1=_param(meta, "plant_m1", "arm.m1", default=a.m1),
                     m2=_param(meta, "plant_m2", "arm.m2", default=a.m2),
                     I1=_param(meta, "plant_I1", "arm.I1", default=a.I1),
                     I2=_param(meta, "plant_I2", "arm.I2", default=a.I2),
                     g=_param(meta, "plant_g", "arm.g", default=a.g))


def _gears(meta):
    from .reference.params import GEAR_RATIOS
    return (_param(meta, "plant_r1", "gear1.r", default=GEAR_RATIOS[0]),
            _param(meta, "plant_r2", "gear2.r", default=GEAR_RATIOS[1]))


def desired_path(sig, meta):
    """Desired end-effector path from the motor-angle references.

    Parameters
    ----------
    sig : mapping
        Needs ``qm1_ref`` and ``qm2_ref``.
    meta : dict
        Run metadata (arm parameters and gear ratios of the run).

    Returns
    -------
    x, y : numpy.ndarray
        Forward kinematics of ``(qm1_ref / r1, qm2_ref / r2)`` [m].
    """
    from .reference.arm import forward_kinematics
    r1, r2 = _gears(meta)
    q = np.vstack([sig["qm1_ref"] / r1, sig["qm2_ref"] / r2])
    return forward_kinematics(q, _arm_params(meta))


def _has_refs(sig, meta):
    # the open-loop model outputs placeholders for the references: no controller
    if "qm1_ref" not in sig or "qm2_ref" not in sig:
        return False
    return "pd_Kp" in (meta.get("parameters") or {}) or not np.allclose(sig["qm1_ref"], 0)


def _finish(fig, axes, t):
    for ax in np.atleast_1d(axes):
        ax.grid(alpha=0.3)
        ax.set_xlim(float(t[0]), float(t[-1]))
        if ax.get_legend_handles_labels()[0]:
            ax.legend(loc="best", fontsize=8)
    fig.tight_layout()
    return fig


SPIKE_WINDOW = 0.02
"""Fraction of a run's span at its start inside which a spike is an initial transient."""

SPIKE_FACTOR = 3.0
"""An initial transient is kept off scale when it reaches farther than this many times
the half-range of the rest of the curve from the rest's centre."""


def _clip_initial_transient(ax, t, unit=""):
    """Scale ``ax`` to the curves after the initial transient, when that transient would
    flatten them (a t = 0 torque of -172 N.m against a +-5 N.m run), and say so.

    Returns
    -------
    bool
        True when the axis was rescaled.
    """
    t = np.asarray(t, dtype=float)
    if len(t) < 10:
        return False
    t_cut = t[0] + SPIKE_WINDOW * (t[-1] - t[0])
    early, late = [], []
    for ln in ax.get_lines():
        x, y = np.asarray(ln.get_xdata(), float), np.asarray(ln.get_ydata(), float)
        if len(x) != len(y) or len(x) < 2:
            continue  # axhline and the like
        ok = np.isfinite(y)
        early.append(y[ok & (x <= t_cut)])
        late.append(y[ok & (x > t_cut)])
    if not early or not any(len(e) for e in early) or not any(len(v) for v in late):
        return False
    e, v = np.concatenate(early), np.concatenate(late)
    lo, hi = float(v.min()), float(v.max())
    mid, half = 0.5 * (lo + hi), max(0.5 * (hi - lo), 1e-12 * max(1.0, abs(lo), abs(hi)))
    reach = float(np.max(np.abs(e - mid)))
    if reach <= SPIKE_FACTOR * half:
        return False
    pad = 0.08 * (hi - lo) if hi > lo else 0.5
    ax.set_ylim(lo - pad, hi + pad)
    worst = float(e[np.argmax(np.abs(e - mid))])
    u = f" {unit}" if unit else ""
    ax.annotate(f"off scale before t = {t_cut:.3g} s: initial transient to {worst:.4g}{u}",
                xy=(0.01, 0.02 if worst < mid else 0.93), xycoords="axes fraction",
                fontsize=7, color="dimgray")
    return True


def _title(meta, name, width=100):
    """``name: description`` wrapped to lines of ``width`` characters (two at most, the
    second cut with '...'), so a 9-inch figure's title fits at font size 10."""
    import textwrap
    d = " ".join((meta.get("description") or "").split())
    if len(name) + 2 + len(d) <= width:
        return f"{name}: {d}" if d else name
    lines = textwrap.wrap(f"{name}: {d}", width)
    if len(lines) > 2:
        lines = [lines[0], textwrap.shorten(" ".join(lines[1:]), width, placeholder=" ...")]
    return "\n".join(lines)
