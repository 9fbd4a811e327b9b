"""Figures of the thesis drawn from scenario results (matplotlib, Agg backend).

For an arm scenario (``q1``, ``q2``, ``qm*`` ... in its CSV):

* ``<name>_angles.png`` -- motor angles against their references;
* ``<name>_errors.png`` -- tracking errors ``qm_ref - qm``;
* ``<name>_control.png`` -- PD outputs ``u_pd*`` and, where present, the
  feed-forward voltages ``u_ff*`` and the motor voltages;
* ``<name>_torques.png`` -- joint torques (and computed torques ``tau_ctc*``);
* ``<name>_disturbance.png`` -- disturbance torques ``tau_d*`` (when recorded);
* ``<name>_ee3d.png`` -- end-effector path ``(x_ee, y_ee)`` over time as a 3D
  curve against the desired path, i.e. the forward kinematics of the motor
  references divided by the gear ratios (figures 2.17, 3.6, 3.9, 3.15, 3.17,
  4.14), beside it the x-y path and the Cartesian error in mm;
* ``<name>_zoom.png`` and ``<name>_network.png`` for a network scenario, and
  ``<name>_total_disturbance.png`` (figures 4.10-4.11) from :func:`plot_all`:
  :mod:`pyharness.thesis_figures`.

For an n-joint manipulator scenario (``q[j]``, ``q_ref[j]``, ``e[j]``, ``tau[j]``,
``p_ee[k]``, ArmTracking.Manipulators.Scenarios): ``<name>_angles.png``,
``<name>_errors.png``, ``<name>_torques.png`` (one panel per joint) and
``<name>_ee3d.png``, the end-effector path in the base frame against the desired
path (the toolbox's forward kinematics of ``q_ref``, where the robot is known):
:mod:`pyharness.manipulator_plots`. Any recorded signal of one or several runs:
:func:`plot_signals` (:mod:`pyharness.signal_plots`).

For the open-loop scenario (no references) the joint angles replace the
angle/error figures and the 3D view has no desired path. For a motor
scenario (``theta_m`` ...) the step-response figures 2.9-2.12 / 3.3 are drawn.
:func:`animate_arm` (:mod:`pyharness.animation`) writes a GIF of the two links
moving with the end-effector trace and a magnified window on the end effector.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .animation import animate_arm
from .errors import PlotError
from .manipulator_plots import manipulator_figures
from .plot_common import (SPIKE_FACTOR, SPIKE_WINDOW, _C1, _C2, _arm_params,  # noqa: F401
                          _clip_initial_transient, _finish, _gears, _has_refs, _param,
                          _title, desired_path, load_result, plt)
from .signal_plots import plot_signals, signal_figure

__all__ = [
    "PlotError",
    "load_result",
    "arm_figures",
    "motor_figures",
    "manipulator_figures",
    "figures_for",
    "plot_scenario",
    "animate_arm",
    "plot_all",
    "signal_figure",
    "plot_signals",
    "desired_path",
    "DEFAULT_GIF_SCENARIO",
]

DEFAULT_GIF_SCENARIO = "arm_ctc_ffc_unstructured"
"""Scenario animated by ``python -m pyharness plot`` unless told otherwise."""

def arm_figures(name, t, sig, meta):
    """Figures of an arm scenario.

    Parameters
    ----------
    name : str
    t : numpy.ndarray
    sig : dict of str to numpy.ndarray
    meta : dict

    Returns
    -------
    dict of str to matplotlib.figure.Figure
        Keyed by the file suffix (``angles``, ``errors``, ``control``,
        ``torques``, ``disturbance``, ``ee3d``).
    """
    figs = {}
    refs = _has_refs(sig, meta)
    title = _title(meta, name)
    if refs:
        fig, axes = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
        for ax, k, c in ((axes[0], 1, _C1), (axes[1], 2, _C2)):
            ax.plot(t, sig[f"qm{k}_ref"], color="black", ls="--", lw=1.2,
                    label=f"qm{k}_ref (reference)")
            ax.plot(t, sig[f"qm{k}"], color=c, lw=1.3, label=f"qm{k} (motor {k})")
            ax.set_ylabel(f"motor {k} angle [rad]")
        axes[0].set_title(title + "\nmotor angles and references", fontsize=10)
        axes[-1].set_xlabel("time [s]")
        figs["angles"] = _finish(fig, axes, t)

        fig, axes = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
        for ax, k, c in ((axes[0], 1, _C1), (axes[1], 2, _C2)):
            e = sig[f"qm{k}_ref"] - sig[f"qm{k}"]
            ax.plot(t, e, color=c, lw=1.2, label=f"e{k} = qm{k}_ref - qm{k}")
            ax.axhline(0, color="gray", lw=0.7)
            ax.set_ylabel(f"error motor {k} [rad]")
        axes[0].set_title(title + "\ntracking errors (motor side)", fontsize=10)
        axes[-1].set_xlabel("time [s]")
        figs["errors"] = _finish(fig, axes, t)
    else:
        # one panel per joint, as the thesis's figures 2.13 (shoulder) and 2.14 (elbow):
        # the elbow turns through hundreds of degrees while the shoulder swings within
        # 90, so a shared axis would flatten the shoulder's swing
        fig, axes = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
        for ax, k, c, joint, fig_no in ((axes[0], 1, _C1, "shoulder", "2.13"),
                                        (axes[1], 2, _C2, "elbow", "2.14")):
            ax.plot(t, np.degrees(sig[f"q{k}"]), color=c,
                    label=f"q{k} ({joint}; thesis figure {fig_no})")
            ax.set_ylabel(f"{joint} angle q{k} [deg]")
        axes[0].set_title(title + "\njoint angles (open loop)", fontsize=10)
        axes[-1].set_xlabel("time [s]")
        figs["angles"] = _finish(fig, axes, t)

    has_ff = "u_ff1" in sig
    ctrl = [n for n in ("u_pd1", "u_pd2") if n in sig and refs]
    if ctrl or has_ff:
        fig, axes = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
        for ax, k, c in ((axes[0], 1, _C1), (axes[1], 2, _C2)):
            if f"u_pd{k}" in sig:
                ax.plot(t, sig[f"u_pd{k}"], color=c, lw=1.2, label=f"u_pd{k} (PD)")
            if f"u_ff{k}" in sig:
                ax.plot(t, sig[f"u_ff{k}"], color="tab:green", lw=1.2, ls="--",
                        label=f"u_ff{k} (feed-forward)")
            if has_ff and f"v{k}" in sig:
                ax.plot(t, sig[f"v{k}"], color="gray", lw=0.8, alpha=0.8,
                        label=f"v{k} = u_pd{k} + u_ff{k}")
            ax.set_ylabel(f"motor {k} voltage [V]")
        axes[0].set_title(title + "\ncontroller outputs", fontsize=10)
        axes[-1].set_xlabel("time [s]")
        for ax in axes:
            _clip_initial_transient(ax, t, "V")
        figs["control"] = _finish(fig, axes, t)

    ctc = "tau_ctc1" in sig
    fig, axes = plt.subplots(2 if ctc else 1, 1, figsize=(9, 6 if ctc else 4.5), sharex=True)
    axes = np.atleast_1d(axes)
    axes[0].plot(t, sig["tau1"], color=_C1, lw=1.2, label="tau1 (shoulder)")
    axes[0].plot(t, sig["tau2"], color=_C2, lw=1.2, label="tau2 (elbow)")
    axes[0].set_ylabel("joint torque [N m]")
    axes[0].set_title(title + "\njoint torques M(q) qdd + h(q, qd)", fontsize=10)
    if ctc:
        axes[1].plot(t, 1e3 * sig["tau_ctc1"], color=_C1, lw=1.2, label="tau_ctc1 (motor 1)")
        axes[1].plot(t, 1e3 * sig["tau_ctc2"], color=_C2, lw=1.2, label="tau_ctc2 (motor 2)")
        axes[1].set_ylabel("computed torque\non the rotor [mN m]")
    axes[-1].set_xlabel("time [s]")
    _clip_initial_transient(axes[0], t, "N m")
    if ctc:
        _clip_initial_transient(axes[1], t, "mN m")
    figs["torques"] = _finish(fig, axes, t)

    if "tau_d1" in sig:
        fig, ax = plt.subplots(figsize=(9, 4))
        ax.plot(t, sig["tau_d1"], color=_C1, lw=1.5, label="tau_d1 (joint 1)")
        ax.plot(t, sig["tau_d2"], color=_C2, lw=1.5, ls="--", label="tau_d2 (joint 2)")
        ax.set_ylabel("disturbance torque [N m]")
        ax.set_xlabel("time [s]")
        lo = min(0.0, float(np.min(sig["tau_d1"])), float(np.min(sig["tau_d2"])))
        hi = max(float(np.max(sig["tau_d1"])), float(np.max(sig["tau_d2"])))
        pad = 0.1 * (hi - lo) if hi > lo else 0.5
        ax.set_ylim(lo - pad, hi + pad)  # a flat zero line otherwise autoscales to +-0.05
        ax.set_title(title + "\ndisturbance torques", fontsize=10)
        figs["disturbance"] = _finish(fig, ax, t)

    from .thesis_figures import network_figure, zoom_figure
    for key, make in (("network", network_figure), ("zoom", zoom_figure)):
        fig = make(name, t, sig, meta)
        if fig is not None:
            figs[key] = fig

    figs["ee3d"] = _ee3d(name, t, sig, meta, refs, title)
    return figs


def _ee3d(name, t, sig, meta, refs, title):
    """The end-effector path: over time in 3D, as x-y, and the Cartesian error in mm."""
    fig = plt.figure(figsize=(15, 5.6))
    grid = fig.add_gridspec(2, 3, width_ratios=[1.25, 1, 1], height_ratios=[1, 1])
    ax = fig.add_subplot(grid[:, 0], projection="3d")
    xy = fig.add_subplot(grid[:, 1])
    if refs:
        xd, yd = desired_path(sig, meta)
        ax.plot(xd, yd, t, color="black", ls="--", lw=1.2, label="desired (FK of references)")
        xy.plot(xd, yd, color="black", ls="--", lw=1.2, label="desired")
    ax.plot(sig["x_ee"], sig["y_ee"], t, color="tab:red", lw=1.2, label="actual end effector")
    xy.plot(sig["x_ee"], sig["y_ee"], color="tab:red", lw=1.0, label="actual")
    ax.set_xlabel("x_ee [m]")
    ax.set_ylabel("y_ee [m]")
    ax.set_zlabel("time [s]")
    ax.set_zlim(float(t[0]), float(t[-1]))
    # a 3.5 mm x range gets seven crowded tick labels otherwise
    from matplotlib.ticker import MaxNLocator
    ax.xaxis.set_major_locator(MaxNLocator(4))
    ax.yaxis.set_major_locator(MaxNLocator(5))
    ax.view_init(elev=22, azim=-60)
    ax.legend(loc="upper left", fontsize=8)
    ax.set_title("over time", fontsize=9)
    xy.set_xlabel("x_ee [m]")
    xy.set_ylabel("y_ee [m]")
    xy.xaxis.set_major_locator(MaxNLocator(4))
    xy.grid(alpha=0.3)
    xy.legend(loc="best", fontsize=8)
    xy.set_title("x-y plane", fontsize=9)
    if refs:
        ex, ey = 1e3 * (sig["x_ee"] - xd), 1e3 * (sig["y_ee"] - yd)
        er = fig.add_subplot(grid[0, 2])
        er.plot(t, np.hypot(ex, ey), color="tab:red", lw=1.1, label="|p - p_d|")
        er.set_ylabel("distance [mm]")
        er.set_title("Cartesian error", fontsize=9)
        comp = fig.add_subplot(grid[1, 2], sharex=er)
        comp.plot(t, ex, color=_C1, lw=1.0, label="x - x_d")
        comp.plot(t, ey, color=_C2, lw=1.0, label="y - y_d")
        comp.axhline(0, color="gray", lw=0.6)
        comp.set_ylabel("components [mm]")
        comp.set_xlabel("time [s]")
        for a in (er, comp):
            a.grid(alpha=0.3)
            a.legend(loc="best", fontsize=8)
            a.set_xlim(float(t[0]), float(t[-1]))
            _clip_initial_transient(a, t, "mm")
    sub = "end-effector path" + ("" if refs else " (open loop: no desired path)")
    fig.suptitle(title + "\n" + sub, fontsize=10)
    fig.tight_layout()
    return fig


def motor_figures(name, t, sig, meta):
    """Step-response figures of a motor scenario (figures 2.9-2.12, 3.3).

    Parameters
    ----------
    name : str
    t : numpy.ndarray
    sig : dict of str to numpy.ndarray
    meta : dict

    Returns
    -------
    dict of str to matplotlib.figure.Figure
    """
    title = _title(meta, name)
    ms = 1e3 * t
    figs = {}
    specs = [("angle", "theta_m", "motor angle [rad]", 1.0),
             ("speed", "w_m", "motor speed [rad/s]", 1.0),
             ("current", "i_a", "armature current [A]", 1.0),
             ("torque", "tau_m", "motor torque Km i [mN m]", 1e3)]
    for key, s, label, scale in specs:
        if s not in sig:
            continue
        fig, ax = plt.subplots(figsize=(8, 4.2))
        ax.plot(ms, scale * sig[s], color=_C1, lw=1.4, label=s)
        if key == "angle" and "theta_ref" in sig:
            ref = sig["theta_ref"]
            ax.plot(ms, ref, color="black", ls="--", lw=1.0, label="theta_ref")
            ax.fill_between(ms, 0.98 * ref, 1.02 * ref, color="gray", alpha=0.2,
                            label="+-2 % band")
            from .thesis_figures import settling_time
            final = float(ref[-1])
            ts = settling_time(t, sig[s], final, 0.02 * abs(final))
            if np.isfinite(ts) and ts > 0:
                ax.axvline(1e3 * ts, color=_C1, ls="-.", lw=1.0,
                           label=f"ours: 2 % settling time {1e3 * ts:.3g} ms")
            ax.axvline(20.0, color="black", ls="--", lw=1.0,
                       label="thesis: t_s = 20 ms (section 3.1)")
        if "tau_L" in sig and np.any(sig["tau_L"] != 0):
            t_on = float(t[np.argmax(sig["tau_L"] != 0)])
            ax.axvline(1e3 * t_on, color="gray", ls=":", lw=1.0,
                       label=f"load {sig['tau_L'].max():g} N m on at {t_on:g} s")
        ax.set_xlabel("time [ms]")
        ax.set_ylabel(label)
        ax.set_title(title + f"\n{label.split(' [')[0]} {s}", fontsize=10)
        ax.grid(alpha=0.3)
        ax.set_xlim(float(ms[0]), float(ms[-1]))
        ax.legend(loc="best", fontsize=8)
        fig.tight_layout()
        figs[key] = fig
    if "v" in sig and "theta_ref" in sig:
        fig, ax = plt.subplots(figsize=(8, 4.2))
        ax.plot(ms, sig["v"], color="tab:green", lw=1.4, label="v (PD output)")
        ax.set_xlabel("time [ms]")
        ax.set_ylabel("motor voltage [V]")
        ax.set_title(title + "\nmotor voltage v", fontsize=10)
        ax.grid(alpha=0.3)
        ax.set_xlim(float(ms[0]), float(ms[-1]))
        ax.legend(loc="best", fontsize=8)
        fig.tight_layout()
        figs["voltage"] = fig
    return figs


def figures_for(name, t, sig, meta):
    """Figures of one result, arm or motor according to its signals.

    Returns
    -------
    dict of str to matplotlib.figure.Figure

    Raises
    ------
    PlotError
        If the signals are neither an arm's nor a motor's.
    """
    if {"q1", "q2", "x_ee", "y_ee", "tau1", "tau2"} <= set(sig):
        return arm_figures(name, t, sig, meta)
    if {"q[1]", "q_ref[1]", "e[1]", "tau[1]", "p_ee[1]"} <= set(sig):
        return manipulator_figures(name, t, sig, meta)
    if "theta_m" in sig:
        return motor_figures(name, t, sig, meta)
    raise PlotError(f"{name}: neither arm signals (q1, q2, x_ee, ...) nor motor signals "
                    f"(theta_m, ...) in the result")


def plot_scenario(name, results_dir="results", out_dir=None, dpi=100):
    """Write the PNGs of one scenario.

    Parameters
    ----------
    name : str
    results_dir : path-like
    out_dir : path-like, optional
        Default ``<results_dir>/plots``.
    dpi : int

    Returns
    -------
    list of Path
    """
    t, sig, meta = load_result(name, results_dir)
    out = Path(out_dir) if out_dir is not None else Path(results_dir) / "plots"
    out.mkdir(parents=True, exist_ok=True)
    paths = []
    for key, fig in figures_for(name, t, sig, meta).items():
        p = out / f"{name}_{key}.png"
        fig.savefig(p, dpi=dpi)
        plt.close(fig)
        paths.append(p)
    return paths


def plot_all(names=None, results_dir="results", out_dir=None, gif="auto"):
    """Plot several scenarios and animate one.

    Parameters
    ----------
    names : sequence of str, optional
        Default: every ``*.csv`` result in ``results_dir``.
    results_dir : path-like
    out_dir : path-like, optional
        Default ``<results_dir>/plots``.
    gif : str or None
        Scenario to animate; ``"auto"``: the first arm scenario of ``names`` when
        they are given, else :data:`DEFAULT_GIF_SCENARIO`; None for no animation.
        Skipped when the scenario has no result.

    Returns
    -------
    list of Path
        The PNGs of every scenario, ``<name>_total_disturbance.png`` for each
        network run whose run without the network
        (:data:`pyharness.thesis_figures.WITHOUT_NETWORK`) is in the folder too,
        and the GIF.
    """
    from .thesis_figures import WITHOUT_NETWORK, disturbance_figure
    rdir = Path(results_dir)
    given = bool(names)
    if not names:
        names = sorted(p.stem for p in rdir.glob("*.csv"))
    out = Path(out_dir) if out_dir is not None else rdir / "plots"
    paths = []
    arms = []
    for n in names:
        paths += plot_scenario(n, rdir, out)
        if any(p.name == f"{n}_ee3d.png" for p in paths):
            arms.append(n)
    for n in names:
        other = WITHOUT_NETWORK.get(n)
        if other and (rdir / f"{other}.csv").is_file():
            fig = disturbance_figure(n, load_result(n, rdir), other, load_result(other, rdir))
            p = out / f"{n}_total_disturbance.png"
            fig.savefig(p, dpi=100)
            plt.close(fig)
            paths.append(p)
    if gif == "auto":
        gif = (arms[0] if arms else None) if given else DEFAULT_GIF_SCENARIO
    if gif and gif in names and (rdir / f"{gif}.csv").is_file():
        paths.append(animate_arm(gif, rdir, out / f"{gif}_arm.gif"))
    return paths
