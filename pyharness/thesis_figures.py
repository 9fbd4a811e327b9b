"""Figures of the thesis's claims that a whole-run plot cannot show.

* ``<name>_zoom.png`` -- the first 100 ms, where chapter 4's time claims live:
  OTC's PD + FFC outputs "reached 0.006 V within about 9 mSec" (section 4.4.1,
  figure 4.13) and FEL's PD outputs decaying to 0.36 V and 0.042 V "within a
  period of 77 mSec" (section 4.4.2, figure 4.17). Our decay time (the 2 %
  settling time of the signal towards its value at 100 ms) is marked beside
  the thesis's. The PD step's settling time (section 3.1, t_s = 20 ms) is
  marked on the motor-angle figure of :mod:`pyharness.plots`, whose run is
  100 ms long.
* ``<name>_network.png`` -- the network's outputs ``nn_y*`` and its index
  ``nn_E``.
* ``<name>_total_disturbance.png`` -- figures 4.10 and 4.11 in one: the total
  disturbance torque on each motor's rotor, without the network (the
  computed-torque run :data:`WITHOUT_NETWORK` names) and with it, over the run
  and around the disturbance step at 5 s, with the 9 ms of section 4.4.1.

The total disturbance torque on motor ``k`` is what the computed-torque
controller (and the network) add on the rotor minus the load the gear passes
back: ``tau_ctc_k + nn_y_k - (tau_k + tau_d_k) / r_k`` (zero when the
controllers' model is exact and no torque disturbs the joint).
"""

from __future__ import annotations

import numpy as np

from .plot_common import _C1, _C2, _clip_initial_transient, _gears, _title, plt

__all__ = ["ZOOM_END", "THESIS_DECAY", "WITHOUT_NETWORK", "decay_time", "settling_time",
           "total_disturbance", "zoom_figure", "network_figure", "disturbance_figure"]

ZOOM_END = 0.1
"""End of the zoom window [s]."""

THESIS_DECAY = {
    "otc": {"time": 9e-3, "level": (0.006, 0.006), "signal": "u_pd + u_ff",
            "source": "section 4.4.1, figure 4.13"},
    "fel": {"time": 77e-3, "level": (0.36, 0.042), "signal": "u_pd",
            "source": "section 4.4.2, figure 4.17"},
}
"""The thesis's decay claims: time [s], the levels reached [V] per motor, what decays."""

WITHOUT_NETWORK = {"arm_otc": "arm_ctc_ffc_disturbed", "arm_otc_online": "arm_ctc_ffc_disturbed"}
"""Network run -> the computed-torque run under the same conditions (figure 4.10;
``pyharness run scenarios/studies/arm_ctc_ffc_disturbed.toml``)."""


def settling_time(t, y, final, band):
    """Last time at which ``|y - final| > band`` (linearly interpolated); 0 if never,
    inf if still outside at the end."""
    t = np.asarray(t, dtype=float)
    dev = np.abs(np.asarray(y, dtype=float) - final) - band
    outside = np.flatnonzero(dev > 0)
    if len(outside) == 0:
        return 0.0
    k = outside[-1]
    if k == len(t) - 1:
        return float("inf")
    return float(t[k] + dev[k] / (dev[k] - dev[k + 1]) * (t[k + 1] - t[k]))


def decay_time(t, y, t_end=ZOOM_END, band=0.02):
    """Time after which ``y`` stays within ``band`` of its decay, towards its value at ``t_end``.

    The band is ``band * |y(t0) - y(t_end)|``: the 2 % settling time of the decay from
    the first sample to the value at ``t_end``.
    """
    t, y = np.asarray(t, dtype=float), np.asarray(y, dtype=float)
    keep = t <= t_end + 1e-12
    t, y = t[keep], y[keep]
    final = float(y[-1])
    return settling_time(t, y, final, band * max(abs(float(y[0]) - final), 1e-15))


def total_disturbance(sig, meta, k):
    """Total disturbance torque on motor ``k``'s rotor [N.m] (see the module docstring)."""
    r = _gears(meta)[k - 1]
    add = sig[f"tau_ctc{k}"] + (sig[f"nn_y{k}"] if f"nn_y{k}" in sig else 0.0)
    return add - (sig[f"tau{k}"] + sig.get(f"tau_d{k}", 0.0)) / r


def _kind(sig):
    if "nn_y1" not in sig or "u_pd1" not in sig:
        return None
    return "otc" if "u_ff1" in sig else "fel"


def zoom_figure(name, t, sig, meta):
    """The first :data:`ZOOM_END` seconds of a network scenario (None for others).

    Returns
    -------
    matplotlib.figure.Figure or None
    """
    kind = _kind(sig)
    if kind is None or t[-1] < ZOOM_END:
        return None
    claim = THESIS_DECAY[kind]
    keep = t <= ZOOM_END + 1e-12
    ms = 1e3 * t[keep]
    fig, axes = plt.subplots(2, 1, figsize=(9, 6.4), sharex=True)
    for ax, k, c in ((axes[0], 1, _C1), (axes[1], 2, _C2)):
        y = sig[f"u_pd{k}"] + (sig[f"u_ff{k}"] if kind == "otc" else 0.0)
        label = f"u_pd{k} + u_ff{k}" if kind == "otc" else f"u_pd{k}"
        ax.plot(ms, y[keep], color=c, lw=1.4, label=f"{label} (ours)")
        ours = decay_time(t, y)
        level = claim["level"][k - 1]
        ax.axhline(level, color="black", ls=":", lw=1.0,
                   label=f"thesis: reaches {level:g} V")
        ax.axvline(1e3 * claim["time"], color="black", ls="--", lw=1.0,
                   label=f"thesis: within {1e3 * claim['time']:g} ms")
        if np.isfinite(ours):
            ax.axvline(1e3 * ours, color=c, ls="-.", lw=1.0,
                       label=f"ours: 2 % settled at {1e3 * ours:.3g} ms "
                             f"(to {float(y[keep][-1]):.3g} V)")
        ax.set_ylabel(f"motor {k} [V]")
        _clip_initial_transient(ax, t[keep] * 1e3, "V")
    what = "PD + feed-forward outputs" if kind == "otc" else "PD outputs"
    axes[0].set_title(_title(meta, name) + f"\nfirst {1e3 * ZOOM_END:g} ms: {what} "
                      f"({claim['source']})", fontsize=10)
    axes[-1].set_xlabel("time [ms]")
    for ax in axes:
        ax.grid(alpha=0.3)
        ax.set_xlim(0.0, 1e3 * ZOOM_END)
        ax.legend(loc="best", fontsize=7)
    fig.tight_layout()
    return fig


def network_figure(name, t, sig, meta):
    """The network's outputs and its performance index (None without a network).

    Returns
    -------
    matplotlib.figure.Figure or None
    """
    if "nn_y1" not in sig:
        return None
    units = meta.get("units") or {}
    panels = [("nn_y1", "nn_y2")] + ([("nn_E",)] if "nn_E" in sig else [])
    fig, axes = plt.subplots(len(panels), 1, figsize=(9, 3 * len(panels) + 0.6), sharex=True,
                             squeeze=False)
    axes = axes[:, 0]
    for ax, names in zip(axes, panels):
        for n, c in zip(names, (_C1, _C2)):
            ax.plot(t, sig[n], color=c, lw=1.1, label=n)
        unit = units.get(names[0], "")
        what = "index E" if names == ("nn_E",) else "network outputs"
        ax.set_ylabel(f"{what} [{unit}]" if unit else what)
        ax.grid(alpha=0.3)
        ax.legend(loc="best", fontsize=8)
        _clip_initial_transient(ax, t, unit)
    axes[0].set_title(_title(meta, name) + "\nnetwork outputs and performance index",
                      fontsize=10)
    axes[-1].set_xlabel("time [s]")
    axes[-1].set_xlim(float(t[0]), float(t[-1]))
    fig.tight_layout()
    return fig


def disturbance_figure(name, with_net, without_name, without_net, *, t_step=None,
                       window=(-0.005, 0.03)):
    """Figures 4.10 and 4.11: the total disturbance torque without and with the network.

    Parameters
    ----------
    name : str
        The network run.
    with_net, without_net : tuple
        ``(t, signals, meta)`` of the network run and of the run without it.
    without_name : str
    t_step : float, optional
        Time of the disturbance step; default the network run's ``dist_startTime``.
    window : (float, float)
        Zoom around the step [s], relative to it.

    Returns
    -------
    matplotlib.figure.Figure
    """
    t, sig, meta = with_net
    t0, sig0, meta0 = without_net
    if t_step is None:
        t_step = float((meta.get("parameters") or {}).get("dist_startTime", 5.0))
    fig, axes = plt.subplots(2, 2, figsize=(12, 6.6), sharex="col",
                             gridspec_kw={"width_ratios": [2.2, 1]})
    for row, k, c, joint in ((0, 1, _C1, "shoulder"), (1, 2, _C2, "elbow")):
        off, on = total_disturbance(sig0, meta0, k), total_disturbance(sig, meta, k)
        for col in (0, 1):
            ax = axes[row, col]
            ax.plot(t0, off, color="gray", lw=1.1, label=f"without network ({without_name})")
            ax.plot(t, on, color=c, lw=1.1, label=f"with network ({name})")
            ax.axhline(0, color="black", lw=0.6)
            ax.grid(alpha=0.3)
        axes[row, 0].set_ylabel(f"{joint} motor [N m]")
        axes[row, 0].set_xlim(float(t[0]), float(t[-1]))
        _clip_initial_transient(axes[row, 0], t, "N m")
        z = axes[row, 1]
        z.set_xlim(t_step + window[0], t_step + window[1])
        sel = (t0 >= t_step + window[0]) & (t0 <= t_step + window[1])
        sel1 = (t >= t_step + window[0]) & (t <= t_step + window[1])
        vals = np.r_[off[sel], on[sel1]]
        if len(vals):
            pad = 0.1 * float(np.ptp(vals)) or 1e-3
            z.set_ylim(float(vals.min()) - pad, float(vals.max()) + pad)
        z.axvline(t_step, color="black", ls=":", lw=0.8)
        z.axvline(t_step + 9e-3, color="black", ls="--", lw=1.0,
                  label="thesis: eliminated within 9 ms")
    axes[0, 0].legend(loc="best", fontsize=7)
    axes[0, 1].legend(loc="lower right", fontsize=7)
    axes[0, 0].set_title(f"{name}: total disturbance torque on each motor rotor\n"
                         f"tau_ctc + nn_y - (tau + tau_d)/r (figures 4.10 and 4.11)",
                         fontsize=10)
    axes[0, 1].set_title(f"around the {t_step:g} s disturbance step", fontsize=10)
    axes[1, 0].set_xlabel("time [s]")
    axes[1, 1].set_xlabel("time [s]")
    fig.tight_layout()
    return fig
