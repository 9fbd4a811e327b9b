"""The arm animation (GIF): the two links moving, and a magnified window that follows
the end effector so its deviation from the desired path can be seen.

On the arm's scale (0.4 m of reach) a tracking error of a few millimetres is
less than a pixel; the right panel shows a square of :data:`ZOOM_HALF_WIDTH`
scaled to the run's largest deviation around the present end-effector position,
with the desired path, the actual trace and the present Cartesian error in mm.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .errors import PlotError
from .plot_common import _arm_params, _has_refs, desired_path, load_result, plt

__all__ = ["animate_arm", "ZOOM_HALF_WIDTH"]

ZOOM_HALF_WIDTH = (0.002, 0.05)
"""Smallest and largest half-width [m] of the magnified window; between them it is three
times the run's largest deviation from the desired path."""


def animate_arm(name, results_dir="results", out_path=None, *, duration=6.0, fps=12,
                dpi=80):
    """GIF of the arm moving: both links, the end-effector trace, the desired path, and a
    magnified window on the end effector.

    Parameters
    ----------
    name : str
        An arm scenario with results in ``results_dir``.
    results_dir : path-like
    out_path : path-like, optional
        Default ``<results_dir>/plots/<name>_arm.gif``.
    duration : float
        Length of the animation [s] (the run is time-lapsed to fit).
    fps : int
    dpi : int
        The figure is 11 x 5.2 inches: 880 x 416 pixels at the default 80.

    Returns
    -------
    Path

    Raises
    ------
    PlotError
        If the result has no joint angles.
    """
    from matplotlib.animation import FuncAnimation, PillowWriter
    t, sig, meta = load_result(name, results_dir)
    if "q1" not in sig or "q2" not in sig:
        raise PlotError(f"{name}: no joint angles q1, q2 to animate")
    arm = _arm_params(meta)
    out = Path(out_path) if out_path else Path(results_dir) / "plots" / f"{name}_arm.gif"
    out.parent.mkdir(parents=True, exist_ok=True)
    n = max(2, int(round(duration * fps)))
    frames = np.linspace(0, len(t) - 1, n).round().astype(int)
    q1, q2 = sig["q1"], sig["q2"]
    x1, y1 = arm.a1 * np.cos(q1), arm.a1 * np.sin(q1)
    x2, y2 = x1 + arm.a2 * np.cos(q1 + q2), y1 + arm.a2 * np.sin(q1 + q2)
    reach = arm.a1 + arm.a2
    refs = _has_refs(sig, meta)
    fig, (ax, zx) = plt.subplots(1, 2, figsize=(11, 5.2),
                                 gridspec_kw={"width_ratios": [1.35, 1]})
    if refs:
        xd, yd = desired_path(sig, meta)
        ax.plot(xd, yd, color="black", ls="--", lw=0.9, label="desired path")
        zx.plot(xd, yd, color="black", ls="--", lw=1.2, label="desired path")
        dev = np.hypot(x2 - xd, y2 - yd)
    else:
        dev = np.zeros_like(t)
    half = float(np.clip(3 * dev.max(), *ZOOM_HALF_WIDTH))
    ax.set_xlim(-0.15 * reach, 1.1 * reach)
    # the pick-and-place motion spans a few centimetres in y: a square box would
    # show it as a line, so the y range is the motion's, padded
    ys = np.r_[y1, y2, 0.0]
    pad = max(0.02, 0.15 * float(ys.max() - ys.min()))
    ax.set_ylim(float(ys.min()) - pad, float(ys.max()) + pad)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.grid(alpha=0.3)
    ax.plot([0], [0], "ks", ms=6)
    (links,) = ax.plot([], [], "o-", color="tab:blue", lw=3, ms=5, label="links")
    (trace,) = ax.plot([], [], color="tab:red", lw=1.0, label="end-effector trace")
    (box,) = ax.plot([], [], color="gray", lw=0.8)
    label = ax.text(0.02, 0.95, "", transform=ax.transAxes, fontsize=10, va="top")
    ax.set_title(f"{name}: arm motion", fontsize=10)
    ax.legend(loc="lower right", fontsize=8)

    (ztrace,) = zx.plot([], [], color="tab:red", lw=1.6, label="actual trace")
    (zpoint,) = zx.plot([], [], "o", color="tab:red", ms=7, label="end effector now")
    (zdes,) = zx.plot([], [], "x", color="black", ms=9, mew=2, label="desired now")
    zlabel = zx.text(0.03, 0.95, "", transform=zx.transAxes, fontsize=10, va="top")
    zx.grid(alpha=0.3)
    zx.set_xlabel("x [m]")
    zx.set_ylabel("y [m]")
    zx.set_title(f"end effector magnified (window {2e3 * half:.3g} mm wide)", fontsize=10)
    zx.legend(loc="lower right", fontsize=8)
    fig.subplots_adjust(left=0.07, right=0.98, bottom=0.11, top=0.92, wspace=0.3)

    def update(k):
        i = frames[k]
        links.set_data([0, x1[i], x2[i]], [0, y1[i], y2[i]])
        trace.set_data(x2[:i + 1], y2[:i + 1])
        label.set_text(f"t = {t[i]:5.2f} s")
        cx, cy = float(x2[i]), float(y2[i])
        box.set_data([cx - half, cx + half, cx + half, cx - half, cx - half],
                     [cy - half, cy - half, cy + half, cy + half, cy - half])
        zx.set_xlim(cx - half, cx + half)
        zx.set_ylim(cy - half, cy + half)
        ztrace.set_data(x2[:i + 1], y2[:i + 1])
        zpoint.set_data([cx], [cy])
        if refs:
            zdes.set_data([xd[i]], [yd[i]])
        zlabel.set_text(f"|p - p_d| = {1e3 * dev[i]:.3g} mm" if refs else "")
        return links, trace, label, box, ztrace, zpoint, zdes, zlabel

    anim = FuncAnimation(fig, update, frames=len(frames), blit=False)
    anim.save(str(out), writer=PillowWriter(fps=fps), dpi=dpi)
    plt.close(fig)
    return out
