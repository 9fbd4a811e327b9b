"""Figures of an n-joint manipulator result (``q[j]``, ``q_ref[j]``, ``e[j]``, ``tau[j]``,
``p_ee[k]``; ArmTracking.Manipulators.Scenarios): one panel per joint for the angles,
errors and torques, and the end-effector path in the base frame against the desired path
(the toolbox's forward kinematics of ``q_ref``, where the robot is known).
:func:`pyharness.plots.figures_for` draws them for such a result."""

from __future__ import annotations

import numpy as np

from .plot_common import _C1, _C2, _finish, _title, plt

__all__ = ["manipulator_figures"]


def _joints(sig):
    n = 0
    while f"q[{n + 1}]" in sig:
        n += 1
    return n


def _robot_of(meta):
    """Toolbox model of a manipulator result (from its FMU's class name), or None."""
    model = ((meta.get("fmu") or {}).get("model_name") or "").rsplit(".", 1)[-1]
    from .reference import manipulators as rm
    for prefix, make in (("Puma560", rm.puma560), ("Scara", rm.scara)):
        if model.startswith(prefix):
            return make()
    return None


def manipulator_figures(name, t, sig, meta):
    """Figures of an n-joint manipulator scenario.

    Parameters
    ----------
    name : str
    t : numpy.ndarray
    sig : dict of str to numpy.ndarray
        ``q[j]``, ``q_ref[j]``, ``e[j]``, ``tau[j]`` (j = 1..n) and ``p_ee[1..3]``.
    meta : dict

    Returns
    -------
    dict of str to matplotlib.figure.Figure
        Keyed by ``angles``, ``errors``, ``torques``, ``ee3d``.
    """
    n = _joints(sig)
    title = _title(meta, name)
    cols = 2 if n > 3 else 1
    rows = -(-n // cols)
    figs = {}
    for key, what in (("angles", "joint coordinates and references (rad; m if prismatic)"),
                      ("errors", "tracking errors e = q_ref - q (rad; m if prismatic)"),
                      ("torques", "joint torques (N.m; N if prismatic)")):
        fig, axes = plt.subplots(rows, cols, figsize=(10, 1.9 * rows + 1.2), sharex=True,
                                 squeeze=False)
        for j in range(1, n + 1):
            ax = axes[(j - 1) % rows, (j - 1) // rows]
            if key == "angles":
                ax.plot(t, sig[f"q_ref[{j}]"], color="black", ls="--", lw=1.1, label="q_ref")
                ax.plot(t, sig[f"q[{j}]"], color=_C1, lw=1.3, label="q")
            elif key == "errors":
                ax.plot(t, sig[f"e[{j}]"], color=_C2, lw=1.2, label="e")
                ax.axhline(0, color="gray", lw=0.7)
            else:
                ax.plot(t, sig[f"tau[{j}]"], color="tab:green", lw=1.2, label="tau")
            ax.set_ylabel(f"joint {j}", fontsize=9)
        for ax in axes[-1]:
            ax.set_xlabel("time [s]")
        fig.suptitle(title + "\n" + what, fontsize=10)
        figs[key] = _finish(fig, axes.ravel(), t)

    fig = plt.figure(figsize=(7.5, 6.5))
    ax = fig.add_subplot(projection="3d")
    p = np.column_stack([sig[f"p_ee[{k}]"] for k in (1, 2, 3)])
    robot = _robot_of(meta)
    if robot is not None:
        q_ref = np.column_stack([sig[f"q_ref[{j}]"] for j in range(1, n + 1)])
        step = max(1, len(t) // 500)
        desired = np.array([robot.fkine(q).t for q in q_ref[::step]])
        ax.plot(*desired.T, color="black", ls="--", lw=1.1, label="desired (fkine of q_ref)")
    ax.plot(*p.T, color=_C1, lw=1.4, label="end-effector")
    ax.scatter(*p[0], color="tab:green", s=25, label="start")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_zlabel("z [m]")
    ax.set_title(f"{name}: end-effector path in the base frame", fontsize=10)
    ax.legend(loc="best", fontsize=8)
    fig.tight_layout()
    figs["ee3d"] = fig
    return figs
