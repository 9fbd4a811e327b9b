"""Studies of the neural controllers (issue 11): iterations per evaluation and learning curves.

The command line (``pyharness nn-study``, in :mod:`pyharness.cli`) calls :func:`main`.

``python -m pyharness nn-study iterations``
    Reads the table of ``sweeps/nn_iterations.toml`` (run it first with
    ``python -m pyharness sweep sweeps/nn_iterations.toml``) and prints Table 4.1's
    four steady-state errors of thesis-mode FEL and OTC (steepest descent, and
    Levenberg-Marquardt in ``arm_*_lm``) against the number ``N`` of iterations per
    evaluation, with ``N * error`` (constant when the error falls as 1/N), and draws them
    on log-log axes.

``python -m pyharness nn-study learning``
    Runs every controller of :data:`LEARNING_SCENARIOS` over 20 periods of the
    pick-and-place (100 s) and prints the RMS and peak tracking error of each motor
    in each period (:func:`period_errors`), and draws them per period on a log scale.

``python -m pyharness nn-study generalisation``
    Runs every controller of :data:`GENERALISATION_SCENARIOS` twice on the second
    pick-and-place pattern of ``Sources.PickAndPlaceSwitched`` (other amplitude and speed):
    continued from the weights learnt in the 20 periods (switch at t = 100 s, one run) and
    from a fresh start (switch at t = 0), and prints the errors of each new period side by side.

Data flow: FMU results (fmpy) or sweep tables -> NumPy metrics here -> text table and PNG.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from .scenarios import STUDY_DIR  # the folder of the study scenario files


__all__ = [
    "TABLE41_KEYS",
    "LEARNING_SCENARIOS",
    "GENERALISATION_SCENARIOS",
    "VOLTAGE_LIMIT",
    "STUDY_DIR",
    "iteration_rows",
    "format_iteration_table",
    "plot_iterations",
    "period_errors",
    "run_learning",
    "write_learning_csv",
    "read_learning_csv",
    "format_learning_table",
    "plot_learning",
    "run_generalisation",
    "format_generalisation_table",
    "learning_verdicts",
    "main",
]

TABLE41_KEYS = ("qm1_ss_hold", "qm1_ss_move", "qm2_ss_hold", "qm2_ss_move")
"""Sweep columns of Table 4.1's four errors: shoulder hold/move, elbow hold/move [rad]."""

_LABELS = ("shoulder hold", "shoulder move", "elbow hold", "elbow move")
_THESIS = {"arm_fel": (0.04, 0.03, 0.005, 0.001), "arm_otc": (0.006, 0.006, 0.006, 0.006)}
_THESIS_N = {"arm_fel": 40, "arm_otc": 39}

LEARNING_SCENARIOS = (
    "arm_pd_learning", "arm_ctc_ffc_learning",
    "arm_otc_learning", "arm_fel_learning",
    "arm_otc_online_learning", "arm_fel_online_learning",
    "arm_otc_lm_learning", "arm_fel_lm_learning",
    "arm_otc_lm_online_learning", "arm_fel_lm_online_learning",
    "arm_rct_learning", "arm_nnlewis_learning",
)
"""Scenario files (``scenarios/studies/``) of the learning curves: 20 periods, Table 3.1 plant,
2 N.m from 5 s. They live beside the regression scenarios, not among them: 100 s runs of
10 s FMUs, judged by ``tests/neural`` rather than by a reference CSV."""

GENERALISATION_SCENARIOS = (
    "arm_otc_online_learning", "arm_fel_online_learning",
    "arm_otc_lm_online_learning", "arm_fel_lm_online_learning",
    "arm_rct_learning", "arm_nnlewis_learning",
)
"""The learning-curve scenarios of the controllers that keep learning (online modes, reference
compensation, Lewis); their models have the switched reference (``ref_switchTime``,
``Scenarios.PartialArmLearning``). The generalisation study runs these."""

VOLTAGE_LIMIT = 12.0
"""Motor rating used by the learning target [V]: the thesis's motors are of the 12 V class."""



# ============================================================ iteration study

def iteration_rows(table):
    """Table 4.1 errors of each scenario against ``nn_N``.

    Parameters
    ----------
    table : path-like
        Result table of ``sweeps/nn_iterations.toml``.

    Returns
    -------
    dict of str to list of dict
        Scenario -> rows sorted by ``nn_N``, each with ``N``, ``wall_time`` and the
        :data:`TABLE41_KEYS` (failed runs are left out).
    """
    from .sweep import read_table
    _, rows = read_table(table)
    out = {}
    for r in rows:
        if r["status"] != "ok":
            continue
        out.setdefault(r["scenario"], []).append(
            {"N": int(round(r["nn_N"])), "wall_time": r["wall_time"],
             **{k: r[k] for k in TABLE41_KEYS}})
    for v in out.values():
        v.sort(key=lambda r: r["N"])
    if not out:
        raise ValueError(f"{table}: no successful run of the iteration sweep")
    return out


def format_iteration_table(by_scenario):
    """Markdown table: N, the four errors, N times each error and the wall time of the run."""
    head = ("| scenario | N | " + " | ".join(_LABELS) + " | N x sh hold | N x el move "
            "| wall time [s] |")
    lines = [head, "|" + "---|" * (head.count("|") - 1)]
    for sc, rows in by_scenario.items():
        if sc in _THESIS:
            lines.append(f"| {sc} (thesis, N = {_THESIS_N[sc]}) | {_THESIS_N[sc]} | " +
                         " | ".join(f"{v:g}" for v in _THESIS[sc]) + " | | | |")
        for r in rows:
            vals = [r[k] for k in TABLE41_KEYS]
            lines.append(f"| {sc} | {r['N']} | " + " | ".join(f"{v:.3g}" for v in vals) +
                         f" | {r['N'] * vals[0]:.3g} | {r['N'] * vals[3]:.3g} "
                         f"| {r['wall_time']:.2f} |")
    return "\n".join(lines)


def plot_iterations(by_scenario, path):
    """Log-log plot of the four errors against N, one panel per scenario, thesis values marked."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    names = list(by_scenario)
    ncol = min(2, len(names))
    nrow = math.ceil(len(names) / ncol)
    fig, axes = plt.subplots(nrow, ncol, figsize=(5.8 * ncol, 4.2 * nrow), squeeze=False,
                             sharex=True)
    for ax in axes.flat[len(names):]:
        ax.set_visible(False)
    for ax, sc in zip(axes.flat, names):
        rows = by_scenario[sc]
        N = np.array([r["N"] for r in rows], float)
        for k, lab, mk in zip(TABLE41_KEYS, _LABELS, "osD^"):
            ax.loglog(N, [r[k] for r in rows], marker=mk, label=lab)
        lm = sc.endswith("_lm")
        if not lm:
            ax.loglog(N, rows[-1][TABLE41_KEYS[0]] * N[-1] / N, "k:", lw=1, label="∝ 1/N")
        base = sc.removesuffix("_lm")
        if base in _THESIS:
            ax.scatter([_THESIS_N[base]] * 4, _THESIS[base], marker="x", color="k", s=50,
                       zorder=5, label=f"thesis (steepest descent, N = {_THESIS_N[base]})")
        ax.set_title(f"{sc}: thesis mode, " +
                     ("Levenberg-Marquardt trials" if lm else "steepest descent"))
        ax.set_xlabel("iterations per evaluation N")
        ax.set_ylabel("Table 4.1 steady-state error [rad]")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7)
    fig.tight_layout()
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return Path(path)


# ============================================================ learning curves

def period_errors(t, ref, actual, period, start=0.0):
    """RMS and peak of ``|ref - actual|`` in each complete period.

    Parameters
    ----------
    t, ref, actual : array_like
        Samples on an increasing time grid [s], [rad].
    period : float
        Length of one repetition of the reference [s].
    start : float
        Start of the first period [s].

    Returns
    -------
    rms, peak : numpy.ndarray
        One value per complete period (RMS by trapezoids over the period).
    """
    t = np.asarray(t, float)
    e = np.abs(np.asarray(ref, float) - np.asarray(actual, float))
    n = int(math.floor((t[-1] - start) / period + 1e-9))
    rms, peak = [], []
    for k in range(n):
        a, b = start + k * period, start + (k + 1) * period
        m = (t >= a - 1e-9) & (t <= b + 1e-9)
        tt, ee = t[m], e[m]
        rms.append(math.sqrt(np.trapezoid(ee ** 2, tt) / (tt[-1] - tt[0])))
        peak.append(float(ee.max()))
    return np.array(rms), np.array(peak)


def _run(name, fmu_dir, scenario_dir, overrides=None, stop_time=None):
    """Run one study scenario: (result, wall time [s]), or (None, error text) when it fails."""
    import time

    from . import scenarios as sc
    from .runner import SimulationError, run_scenario
    t0 = time.time()
    try:
        spec = sc.load_scenario(Path(scenario_dir) / f"{name}.toml",
                                parameter_sets=sc.load_parameter_sets())
        res = run_scenario(spec, fmu_dir=fmu_dir, write=False, overrides=overrides,
                           stop_time=stop_time)
    except (SimulationError, sc.ScenarioError, FileNotFoundError) as exc:
        # a controller that fails is a row of the table, not a crash
        return None, " ".join(str(exc).split())[:160]
    return res, time.time() - t0


def _window(res, wall_time, pattern=1, start=None, end=None):
    """Per-period errors of a result on the chosen reference pattern (1 or 2) in [start, end]."""
    sig, par = res.signals, res.metadata["parameters"]
    suffix = "" if pattern == 1 else "2"
    period = 2 * (par[f"ref_holdTime{suffix}"] + par[f"ref_moveTime{suffix}"])
    if start is None:
        start = par["ref_startTime"]
    m = res.time >= start - 1e-9
    if end is not None:
        m &= res.time <= end + 1e-9
    rms, peak = zip(*(period_errors(res.time[m], sig[f"{q}_ref"][m], sig[q][m], period, start)
                      for q in ("qm1", "qm2")))
    return {"rms": np.array(rms), "peak": np.array(peak),
            "peak_v": tuple(float(np.max(np.abs(sig[v][m]))) for v in ("v1", "v2")),
            "wall_time": wall_time}


def _curves(name, fmu_dir, scenario_dir, overrides=None, stop_time=None, pattern=1, start=None):
    """Run one study scenario; per-period errors of the chosen reference pattern (1 or 2)."""
    res, wall = _run(name, fmu_dir, scenario_dir, overrides, stop_time)
    if res is None:
        return {"error": wall}
    return _window(res, wall, pattern, start)


def run_learning(names=LEARNING_SCENARIOS, fmu_dir="fmus", scenario_dir=STUDY_DIR):
    """Run each learning-curve scenario and compute its per-period errors.

    Returns
    -------
    dict of str to dict
        Scenario -> ``rms``/``peak`` (arrays of shape (2, periods): shoulder, elbow),
        ``peak_v`` (max |v1|, |v2| over the run [V]), ``wall_time`` [s], or ``error``.
    """
    return {name: _curves(name, fmu_dir, scenario_dir) for name in names}


def run_generalisation(names=GENERALISATION_SCENARIOS, fmu_dir="fmus", scenario_dir=STUDY_DIR,
                       switch_time=100.0, new_periods=10, learning=False):
    """Each controller on the second reference pattern, after learning and from a fresh start.

    ``continued``: one run, the first pattern until ``switch_time`` (the 20 learning periods),
    then ``new_periods`` periods of the second one with the weights carried over. ``fresh``:
    the second pattern from t = 0 with the initial weights, the disturbance on from t = 0 too
    (as it is during the whole second part of the continued run). With ``learning``, also
    ``learning``: the first pattern's periods before ``switch_time`` of the same continued run
    (the learning curve, without a run of its own).

    Returns
    -------
    dict of str to dict
        Scenario -> {"continued": curves, "fresh": curves[, "learning": curves]} (curves as
        :func:`run_learning`'s; ``continued`` and ``fresh`` over the new pattern's periods only).
    """
    out = {}
    for name in names:
        period2 = _pattern2_period(name, fmu_dir, scenario_dir)
        res, wall = _run(name, fmu_dir, scenario_dir, {"ref_switchTime": switch_time},
                         switch_time + new_periods * period2)
        if res is None:
            out[name] = {"continued": {"error": wall}}
            if learning:
                out[name]["learning"] = {"error": wall}
        else:
            out[name] = {"continued": _window(res, wall, 2, switch_time)}
            if learning:
                out[name]["learning"] = _window(res, wall, 1, None, switch_time)
        out[name]["fresh"] = _curves(name, fmu_dir, scenario_dir,
                                     {"ref_switchTime": 0.0, "dist_startTime": 0.0},
                                     new_periods * period2, 2, 0.0)
    return out


def _pattern2_period(name, fmu_dir, scenario_dir):
    """Period of the second reference pattern: the scenario's values, else the FMU's start values."""
    from . import scenarios as sc
    from .fmu import default_value, read_fmu
    spec = sc.load_scenario(Path(scenario_dir) / f"{name}.toml",
                            parameter_sets=sc.load_parameter_sets())
    keys = ("ref_holdTime2", "ref_moveTime2")
    par = dict(spec.parameters)
    if not all(k in par for k in keys):
        info = read_fmu(Path(fmu_dir) / f"{spec.fmu}.fmu")
        par = {k: default_value(info.variables[k]) for k in keys} | par
    return 2 * (par[keys[0]] + par[keys[1]])


def format_generalisation_table(gen, periods=(1, 2, 5, 10)):
    """Markdown table: RMS error of each new period, continued beside fresh, peak voltages."""
    cols = " | ".join(f"P{p}" for p in periods)
    lines = [f"| controller | motor | start | RMS: {cols} | max abs v [V] |",
             "|---|---|---|" + "---|" * (len(periods) + 1)]
    for name, runs in gen.items():
        for how in ("continued", "fresh"):
            c = runs[how]
            if "error" in c:
                lines.append(f"| {name} | - | {how} | FAILED: {c['error']} |")
                continue
            for i, motor in enumerate(("shoulder", "elbow")):
                r = c["rms"][i]
                lines.append(f"| {name} | {motor} | {how} | " +
                             " | ".join(f"{r[p - 1]:.2e}" for p in periods if p <= len(r)) +
                             f" | {c['peak_v'][i]:.3g} |")
    return "\n".join(lines)


def learning_verdicts(curves, limit=VOLTAGE_LIMIT, target=1e-3, ratio=0.1):
    """Issue 11's target per controller: last period <= ``ratio`` x first and < ``target`` on
    both motors, and max |v| <= ``limit``. Returns scenario -> (met, reason)."""
    out = {}
    for name, c in curves.items():
        if "error" in c:
            out[name] = (False, "failed")
            continue
        first, last = c["rms"][:, 0], c["rms"][:, -1]
        why = []
        for i, motor in enumerate(("shoulder", "elbow")):
            if last[i] > ratio * first[i]:
                why.append(f"{motor} last/first {last[i] / first[i]:.2g} > {ratio:g}")
            if last[i] >= target:
                why.append(f"{motor} last {last[i]:.2g} rad >= {target:g}")
        vmax = max(c["peak_v"])
        if vmax > limit:
            why.append(f"max |v| {vmax:.3g} V > {limit:g} V")
        out[name] = (not why, "; ".join(why) or "met")
    return out


def write_learning_csv(curves, path):
    """One row per controller, motor and period: ``rms``, ``peak`` [rad] and ``peak_v`` [V]."""
    import csv
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["scenario", "motor", "period", "rms", "peak", "peak_v", "wall_time"])
        for name, c in curves.items():
            if "error" in c:
                continue
            for i, motor in enumerate(("qm1", "qm2")):
                for k, (r, p) in enumerate(zip(c["rms"][i], c["peak"][i])):
                    w.writerow([name, motor, k + 1, repr(float(r)), repr(float(p)),
                                c["peak_v"][i], round(c["wall_time"], 2)])
    return Path(path)


def read_learning_csv(path):
    """Inverse of :func:`write_learning_csv` (the curves of the last ``nn-study learning``)."""
    import csv
    rows = list(csv.DictReader(open(path)))
    curves = {}
    for name in dict.fromkeys(r["scenario"] for r in rows):
        sel = [r for r in rows if r["scenario"] == name]
        per = {m: sorted((r for r in sel if r["motor"] == m), key=lambda r: int(r["period"]))
               for m in ("qm1", "qm2")}
        curves[name] = {
            "rms": np.array([[float(r["rms"]) for r in per[m]] for m in ("qm1", "qm2")]),
            "peak": np.array([[float(r["peak"]) for r in per[m]] for m in ("qm1", "qm2")]),
            "peak_v": tuple(float(per[m][0]["peak_v"]) for m in ("qm1", "qm2")),
            "wall_time": float(sel[0]["wall_time"])}
    return curves


def format_learning_table(curves, periods=(1, 2, 5, 10, 20)):
    """Markdown table: RMS and peak error of each motor in the chosen periods, peak voltages."""
    cols = " | ".join(f"P{p}" for p in periods)
    lines = [f"| controller | motor | RMS: {cols} | peak: {cols} | last/first RMS | max abs v [V] | wall [s] |",
             "|---|---|" + "---|" * (2 * len(periods) + 3)]
    for name, c in curves.items():
        if "error" in c:
            lines.append(f"| {name} | - | FAILED: {c['error']} |")
            continue
        for i, motor in enumerate(("shoulder", "elbow")):
            r, p = c["rms"][i], c["peak"][i]
            sel = [q - 1 for q in periods if q <= len(r)]
            wall = f"{c['wall_time']:.1f}" if i == 0 else ""
            lines.append(f"| {name} | {motor} | " + " | ".join(f"{r[j]:.2e}" for j in sel) +
                         " | " + " | ".join(f"{p[j]:.2e}" for j in sel) +
                         f" | {r[-1] / r[0]:.3g} | {c['peak_v'][i]:.3g} | {wall} |")
    return "\n".join(lines)


def learning_figure(curves):
    """RMS error per period (log scale), one panel per motor, one line per controller,
    the legend below the panels; returns the matplotlib Figure."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.ticker import MaxNLocator
    fig, axes = plt.subplots(1, 2, figsize=(13, 5.8), sharey=True)
    cmap = plt.get_cmap("tab20")
    for k, (name, c) in enumerate(curves.items()):
        if "error" in c:
            continue
        for i, ax in enumerate(axes):
            r = c["rms"][i]
            ax.semilogy(np.arange(1, len(r) + 1), r, color=cmap(k % 20),
                        ls="-" if k % 2 == 0 else "--", marker="os^Dv<>ph*"[k % 10], ms=3,
                        label=name.removesuffix("_learning"))
    for ax, motor in zip(axes, ("shoulder", "elbow")):
        ax.set_title(f"{motor} motor: RMS tracking error per period (5 s; 2 N.m from period 2)",
                     fontsize=10)
        ax.set_xlabel("period")
        ax.xaxis.set_major_locator(MaxNLocator(integer=True))
        ax.axhline(1e-3, color="k", lw=0.8, ls=":")
        ax.text(1, 1.1e-3, "target 1e-3 rad", fontsize=7)
        ax.grid(True, which="both", alpha=0.3)
    axes[0].set_ylabel("RMS |qm_ref - qm| [rad]")
    # one legend for both panels, below them: inside a panel it covered the curves
    handles, labels = axes[0].get_legend_handles_labels()
    ncol = min(6, max(1, len(labels)))
    rows = -(-len(labels) // ncol) if labels else 0
    bottom = min(0.4, 0.02 + 0.04 * rows)
    if labels:
        fig.legend(handles, labels, loc="lower center", ncol=ncol, fontsize=8,
                   bbox_to_anchor=(0.5, 0.0), frameon=False)
    fig.tight_layout(rect=(0, bottom, 1, 1))
    return fig


def plot_learning(curves, path):
    """Write :func:`learning_figure` to ``path`` (PNG)."""
    import matplotlib.pyplot as plt
    fig = learning_figure(curves)
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return Path(path)


def main(study, table="results/sweeps/nn_iterations.csv", plot=None, fmu_dir="fmus",
         scenarios=None, reuse=False, learning_csv="results/nn_learning.csv"):
    """Print the study's table (Markdown) and write its plot; return the number of failures.
    ``fmu_dir`` None: the repository's ``fmus/``."""
    if fmu_dir is None:
        from .scenarios import DEFAULT_FMU_DIR
        fmu_dir = DEFAULT_FMU_DIR
    plot = plot or f"docs/figures/nn_{study}.png"
    if study == "iterations":
        rows = iteration_rows(table)
        print(format_iteration_table(rows))
        print(f"\nplot: {plot_iterations(rows, plot)}")
        return 0
    if study == "generalisation":
        gen = run_generalisation(scenarios or GENERALISATION_SCENARIOS, fmu_dir=fmu_dir)
        print(format_generalisation_table(gen))
        return sum("error" in r for g in gen.values() for r in g.values())
    if reuse:
        curves = read_learning_csv(learning_csv)
    else:
        curves = run_learning(scenarios or LEARNING_SCENARIOS, fmu_dir=fmu_dir)
        write_learning_csv(curves, learning_csv)
    print(format_learning_table(curves))
    print(f"\ntarget (last period <= 1/10 of the first and < 1e-3 rad on both motors, "
          f"|v| <= {VOLTAGE_LIMIT:g} V):")
    for name, (met, why) in learning_verdicts(curves).items():
        print(f"  {name}: {'met' if met else 'not met'}" + ("" if met else f" ({why})"))
    print(f"\nplot: {plot_learning(curves, plot)}")
    return sum("error" in c for c in curves.values())
