"""Any recorded signal of one or several runs on a shared time axis (``pyharness plot
--signal NAME[,NAME] [--runs A B ...] [--tmin --tmax --logy]``)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .errors import PlotError
from .plot_common import load_result, plt

__all__ = ["signal_figure", "plot_signals"]


def signal_figure(signals, runs, *, tmin=None, tmax=None, logy=False):
    """One panel per signal, one line per run, on a shared time axis.

    Parameters
    ----------
    signals : sequence of str
        Recorded variables (columns of the runs' CSVs).
    runs : mapping of str to (t, signals, meta)
        Run name -> what :func:`load_result` returns.
    tmin, tmax : float, optional
        Time window [s]; default the runs' whole span.
    logy : bool
        Plot ``|value|`` on a logarithmic axis (errors decaying over decades).

    Returns
    -------
    matplotlib.figure.Figure

    Raises
    ------
    PlotError
        A run without one of the signals, or an empty time window.
    """
    from .errors import close_matches
    for run, (t, sig, meta) in runs.items():
        for s in signals:
            if s not in sig:
                close = close_matches(s, sig)
                raise PlotError(f"run '{run}' has no signal '{s}'"
                                + (f" (close matches: {close})" if close else "")
                                + "; record it with `pyharness run SCENARIO --signals ...`")
    t0 = min(float(r[0][0]) for r in runs.values()) if tmin is None else float(tmin)
    t1 = max(float(r[0][-1]) for r in runs.values()) if tmax is None else float(tmax)
    if not t1 > t0:
        raise PlotError(f"empty time window: tmin {t0:g} s is not before tmax {t1:g} s")
    fig, axes = plt.subplots(len(signals), 1, figsize=(9, 2.6 * len(signals) + 0.8),
                             sharex=True, squeeze=False)
    for ax, s in zip(axes[:, 0], signals):
        unit = ""
        for run, (t, sig, meta) in runs.items():
            keep = (t >= t0) & (t <= t1)
            if not keep.any():
                raise PlotError(f"run '{run}' has no samples between {t0:g} and {t1:g} s")
            y = np.abs(sig[s][keep]) if logy else sig[s][keep]
            ax.plot(t[keep], y, lw=1.2, label=run)
            unit = unit or (meta.get("units") or {}).get(s, "")
        if logy:
            ax.set_yscale("log")
        label = f"|{s}|" if logy else s
        ax.set_ylabel(f"{label} [{unit}]" if unit else label)
        ax.grid(alpha=0.3, which="both" if logy else "major")
        if len(runs) > 1:
            ax.legend(loc="best", fontsize=8)
    axes[-1, 0].set_xlabel("time [s]")
    axes[-1, 0].set_xlim(t0, t1)
    names = list(runs)
    title = names[0] if len(names) == 1 else f"{len(names)} runs: {', '.join(names)}"
    fig.suptitle(title if len(title) <= 90 else title[:87] + "...", fontsize=10)
    fig.tight_layout()
    return fig


def plot_signals(signals, runs, results_dir="results", out_path=None, *, tmin=None,
                 tmax=None, logy=False, dpi=100):
    """Plot recorded signals of one or several runs into one PNG.

    Parameters
    ----------
    signals : sequence of str
    runs : sequence of str
        Result names in ``results_dir``.
    results_dir : path-like
    out_path : path-like, optional
        Default ``<results_dir>/plots/<first run>[_and_N]_<signals>.png``.
    tmin, tmax, logy, dpi
        See :func:`signal_figure`.

    Returns
    -------
    Path
    """
    if not signals or not runs:
        raise PlotError("give at least one signal and one run")
    data = {r: load_result(r, results_dir) for r in runs}
    fig = signal_figure(list(signals), data, tmin=tmin, tmax=tmax, logy=logy)
    if out_path is None:
        stem = runs[0] + (f"_and_{len(runs) - 1}" if len(runs) > 1 else "")
        tag = "_".join(s.replace("/", "_") for s in signals)
        out_path = Path(results_dir) / "plots" / f"{stem}_{tag[:60]}.png"
    out_path = Path(out_path)
    out_path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out_path, dpi=dpi)
    plt.close(fig)
    return out_path
