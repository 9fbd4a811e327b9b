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

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (the backend must be chosen first)
import numpy as np  # noqa: E402

from .errors import PlotError  # noqa: E402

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

_C1, _C2 = "tab:blue", "tab:orange"


def load_result(name, results_dir="results"):
    """Read ``NAME.csv`` and ``NAME.json`` of a run.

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
        If the CSV does not exist.
    """
    from .results import read_result
    d = Path(results_dir)
    csv = d / f"{name}.csv"
    if not csv.is_file():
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


# the figure families of their own modules draw on this module's helpers
from .animation import animate_arm  # noqa: E402
from .manipulator_plots import manipulator_figures  # noqa: E402
from .signal_plots import plot_signals, signal_figure  # noqa: E402
