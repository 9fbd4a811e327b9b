"""Tube comparison of a result with a reference, and the tolerance file.

Part of :mod:`pyharness.regression` (which re-exports everything here).

Comparison (a tube, in the style of csv-compare / MoPyRegtest)
--------------------------------------------------------------
For every actual sample time ``t`` the reference, linearly interpolated,
defines the band ``[min(ref - tol), max(ref + tol)]`` over the window
``[t - dt, t + dt]``, with ``tol = atol + rtol * |ref|`` taken pointwise.
A sample outside its band fails. The time tolerance ``dt`` therefore
forgives a small shift of a steep edge, and ``atol``/``rtol`` small value
differences. The actual result must also cover the reference's time range
(within ``dt``), contain every compared signal and no NaN.

Signals and tolerances are configured in
``tests/reference_results/tolerances.toml``: global defaults, the signals
compared for each scenario, and per-scenario exceptions, each of which must
carry a non-empty ``comment`` saying why it is needed.

A failing comparison writes ``<out>/<scenario>.diff.csv`` (time, actual,
reference, band and violation of every failed signal) and one
``<out>/<scenario>.<signal>.png`` per failed signal.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from . import scenarios as _sc
from .errors import ToleranceConfigError
from .results import write_csv
from .tomlfile import NUMBER, check_keys, read_toml

__all__ = ["REFERENCE_DIR", "TOLERANCE_FILE", "ROUTES", "Tolerance", "ScenarioConfig",
           "RegressionConfig", "load_config", "tube_bounds", "SignalComparison",
           "compare_signal", "ScenarioComparison", "compare_result", "write_failure_files",
           "plot_tube"]

REFERENCE_DIR = _sc.REPO_ROOT / "tests" / "reference_results"
"""Folder of the committed reference results."""

TOLERANCE_FILE = "tolerances.toml"
"""Name of the signal/tolerance configuration inside :data:`REFERENCE_DIR`."""

ROUTES = ("scipy", "rumoca")
"""Independent routes that may produce a reference."""


# ====================================================================== config

@dataclass(frozen=True)
class Tolerance:
    """Tube half-widths.

    Attributes
    ----------
    atol : float
        Absolute value tolerance, in the signal's unit.
    rtol : float
        Relative value tolerance (fraction of ``|ref|``).
    dt : float
        Time tolerance [s]: the band at ``t`` spans the reference over
        ``[t - dt, t + dt]``.
    """

    atol: float
    rtol: float
    dt: float


@dataclass(frozen=True)
class ScenarioConfig:
    """What is compared for one scenario.

    Attributes
    ----------
    name : str
    signals : tuple of str
        Compared signals, in order.
    route : str
        Default route of ``make-references`` for this scenario.
    reference_interval : float or None
        Sample spacing of the stored reference [s]; None: the scenario's
        output interval.
    tolerances : dict of str to Tolerance
        Effective tolerance of every compared signal.
    comments : dict of str to str
        Signal -> comment of the exception that changed its tolerance.
    """

    name: str
    signals: tuple
    route: str
    reference_interval: float | None
    tolerances: dict
    comments: dict = field(default_factory=dict)


@dataclass(frozen=True)
class RegressionConfig:
    """The whole tolerance file.

    Attributes
    ----------
    defaults : Tolerance
    scenarios : dict of str to ScenarioConfig
    path : Path or None
    """

    defaults: Tolerance
    scenarios: dict
    path: Path | None = None

    def scenario(self, name):
        """Configuration of scenario ``name``.

        Raises
        ------
        ToleranceConfigError
            If the scenario has no entry in the tolerance file.
        """
        try:
            return self.scenarios[name]
        except KeyError:
            raise ToleranceConfigError(
                f"scenario '{name}' has no [scenarios.{name}] entry in {self.path} "
                f"(configured: {', '.join(sorted(self.scenarios)) or 'none'})") from None


_TOL_KEYS = {"atol": NUMBER, "rtol": NUMBER, "dt": NUMBER}
"""Schema of a tolerance table (:func:`pyharness.tomlfile.check_keys`)."""


def _tol_value(table, key, default, where):
    v = table.get(key, default)
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) or v < 0:
        raise ToleranceConfigError(f"{where}: '{key}' must be a finite number >= 0, got {v!r}")
    return float(v)


def load_config(path=None) -> RegressionConfig:
    """Read ``tolerances.toml``.

    Parameters
    ----------
    path : path-like, optional
        Default ``tests/reference_results/tolerances.toml``.

    Returns
    -------
    RegressionConfig

    Raises
    ------
    ToleranceConfigError
        On unknown keys, bad numbers, an exception without a ``comment``, or
        an exception naming a signal the scenario does not compare.
    """
    p = Path(path) if path is not None else REFERENCE_DIR / TOLERANCE_FILE
    if not p.is_file():
        raise ToleranceConfigError(f"tolerance file {p} not found")
    data = read_toml(p, ToleranceConfigError)

    def schema(table, keys, where):
        problems = check_keys(table, keys, where)
        if problems:
            raise ToleranceConfigError(f"{p}: " + "; ".join(problems))

    schema(data, {"defaults": dict, "scenarios": dict}, "")
    d = data.get("defaults", {})
    schema(d, _TOL_KEYS, "defaults")
    defaults = Tolerance(_tol_value(d, "atol", 1e-6, "[defaults]"),
                         _tol_value(d, "rtol", 1e-3, "[defaults]"),
                         _tol_value(d, "dt", 0.0, "[defaults]"))
    scen = {}
    for name, s in data.get("scenarios", {}).items():
        where = f"{p.name} [scenarios.{name}]"
        if not isinstance(s, dict):
            raise ToleranceConfigError(f"{where}: expected a table")
        schema(s, {"signals": list, "route": str, "reference_interval": NUMBER,
                   "exceptions": list}, f"scenarios.{name}")
        sig = s.get("signals")
        if (not isinstance(sig, list) or not sig
                or not all(isinstance(x, str) and x for x in sig)):
            raise ToleranceConfigError(f"{where}: 'signals' must be a non-empty list of names")
        if "time" in sig or len(set(sig)) != len(sig):
            raise ToleranceConfigError(f"{where}: 'signals' must be distinct and not 'time'")
        route = s.get("route", "scipy")
        if route not in ROUTES:
            raise ToleranceConfigError(f"{where}: route must be one of {ROUTES}, got {route!r}")
        interval = s.get("reference_interval")
        if interval is not None:
            interval = _tol_value(s, "reference_interval", None, where)
            if interval <= 0:
                raise ToleranceConfigError(f"{where}: reference_interval must be > 0")
        tols = {x: defaults for x in sig}
        comments = {}
        for k, ex in enumerate(s.get("exceptions", [])):
            ew = f"{where} exception {k + 1}"
            if not isinstance(ex, dict):
                raise ToleranceConfigError(f"{ew}: expected a table")
            schema(ex, {**_TOL_KEYS, "signals": (list, str), "comment": str},
                   f"scenarios.{name}.exceptions[{k}]")
            comment = ex.get("comment")
            if not isinstance(comment, str) or not comment.strip():
                raise ToleranceConfigError(f"{ew}: every exception needs a non-empty "
                                           f"'comment' saying why it is needed")
            names = ex.get("signals")
            if names == "*":
                names = list(sig)
            if not isinstance(names, list) or not names:
                raise ToleranceConfigError(f"{ew}: 'signals' must be a list of names or '*'")
            missing = [x for x in names if x not in sig]
            if missing:
                raise ToleranceConfigError(f"{ew}: signals {missing} are not compared in "
                                           f"this scenario")
            if not set(ex) & {"atol", "rtol", "dt"}:
                raise ToleranceConfigError(f"{ew}: sets none of atol, rtol, dt")
            for x in names:
                old = tols[x]
                tols[x] = Tolerance(_tol_value(ex, "atol", old.atol, ew),
                                    _tol_value(ex, "rtol", old.rtol, ew),
                                    _tol_value(ex, "dt", old.dt, ew))
                comments[x] = (comments[x] + "; " if x in comments else "") + comment.strip()
        scen[name] = ScenarioConfig(name, tuple(sig), route, interval, tols, comments)
    return RegressionConfig(defaults, scen, p)


# ======================================================================= tube

def _sparse_table(values, op):
    table = [values]
    k = 1
    while 2 * k <= len(values):
        prev = table[-1]
        table.append(op(prev[:-k], prev[k:]))
        k *= 2
    return table


def _range_query(table, lo, hi, op):
    # inclusive index ranges [lo, hi], lo <= hi
    length = hi - lo + 1
    j = np.floor(np.log2(np.maximum(length, 1))).astype(int)
    out = np.empty(len(lo))
    for level in np.unique(j):
        sel = j == level
        row = table[level]
        out[sel] = op(row[lo[sel]], row[hi[sel] - (1 << level) + 1])
    return out


def tube_bounds(t_ref, y_ref, t, tol: Tolerance):
    """Lower and upper tube bounds at times ``t``.

    Parameters
    ----------
    t_ref, y_ref : array_like
        Reference samples (``t_ref`` non-decreasing).
    t : array_like
        Times at which the bounds are wanted (the actual result's samples).
    tol : Tolerance

    Returns
    -------
    lower, upper, ref_at_t : numpy.ndarray
        Band edges and the reference interpolated at ``t``.
    """
    t_ref = np.asarray(t_ref, dtype=float)
    y_ref = np.asarray(y_ref, dtype=float)
    t = np.asarray(t, dtype=float)
    lo_env = y_ref - (tol.atol + tol.rtol * np.abs(y_ref))
    hi_env = y_ref + (tol.atol + tol.rtol * np.abs(y_ref))
    ref_t = np.interp(t, t_ref, y_ref)

    def edge(tt):
        yy = np.interp(tt, t_ref, y_ref)
        w = tol.atol + tol.rtol * np.abs(yy)
        return yy - w, yy + w

    a_lo, a_hi = edge(t - tol.dt)
    b_lo, b_hi = edge(t + tol.dt)
    c_lo, c_hi = edge(t)
    lower = np.minimum(np.minimum(a_lo, b_lo), c_lo)
    upper = np.maximum(np.maximum(a_hi, b_hi), c_hi)
    if tol.dt > 0 and len(t_ref):
        # reference samples strictly inside the window
        i0 = np.searchsorted(t_ref, t - tol.dt, side="right")
        i1 = np.searchsorted(t_ref, t + tol.dt, side="left") - 1
        has = i1 >= i0
        if has.any():
            tmin = _sparse_table(lo_env, np.minimum)
            tmax = _sparse_table(hi_env, np.maximum)
            lower[has] = np.minimum(lower[has],
                                    _range_query(tmin, i0[has], i1[has], np.minimum))
            upper[has] = np.maximum(upper[has],
                                    _range_query(tmax, i0[has], i1[has], np.maximum))
    return lower, upper, ref_t


@dataclass
class SignalComparison:
    """Outcome of one signal.

    Attributes
    ----------
    name : str
    passed : bool
    tolerance : Tolerance
    n_samples, n_failed : int
    first_failure, worst_time : float or None
        Time of the first failing sample and of the largest violation [s].
    max_violation : float
        Largest distance outside the band (0 when passed).
    max_abs_error : float
        Largest ``|actual - ref(t)|`` (no time tolerance).
    message : str
    time, actual, reference, lower, upper : numpy.ndarray
        Data of the comparison (kept for the failure files).
    """

    name: str
    passed: bool
    tolerance: Tolerance
    n_samples: int = 0
    n_failed: int = 0
    first_failure: float | None = None
    worst_time: float | None = None
    max_violation: float = 0.0
    max_abs_error: float = 0.0
    message: str = ""
    time: np.ndarray = field(default=None, repr=False)
    actual: np.ndarray = field(default=None, repr=False)
    reference: np.ndarray = field(default=None, repr=False)
    lower: np.ndarray = field(default=None, repr=False)
    upper: np.ndarray = field(default=None, repr=False)

    def intervals(self, max_items=5):
        """Failing time intervals as text, e.g. ``'2.1-2.35 s, 7.0-7.2 s'``."""
        if self.passed or self.time is None:
            return ""
        bad = (self.actual < self.lower) | (self.actual > self.upper) | ~np.isfinite(
            self.actual)
        idx = np.flatnonzero(bad)
        if not len(idx):
            return ""
        breaks = np.flatnonzero(np.diff(idx) > 1)
        starts = np.r_[idx[0], idx[breaks + 1]]
        ends = np.r_[idx[breaks], idx[-1]]
        parts = [f"{self.time[a]:.4g}-{self.time[b]:.4g} s" for a, b in zip(starts, ends)]
        more = f" (+{len(parts) - max_items} more)" if len(parts) > max_items else ""
        return ", ".join(parts[:max_items]) + more


def compare_signal(name, t_ref, y_ref, t, y, tol: Tolerance) -> SignalComparison:
    """Compare one actual signal with its reference tube.

    Parameters
    ----------
    name : str
    t_ref, y_ref : array_like
        Reference samples.
    t, y : array_like
        Actual samples.
    tol : Tolerance

    Returns
    -------
    SignalComparison
    """
    t = np.asarray(t, dtype=float)
    y = np.asarray(y, dtype=float)
    t_ref = np.asarray(t_ref, dtype=float)
    y_ref = np.asarray(y_ref, dtype=float)
    sc = SignalComparison(name, True, tol, n_samples=len(t))
    if not np.all(np.isfinite(y_ref)):
        sc.passed, sc.message = False, "the reference contains NaN or inf"
        return sc
    # compare only where the reference exists (its range widened by dt)
    keep = (t >= t_ref[0] - tol.dt) & (t <= t_ref[-1] + tol.dt)
    t, y = t[keep], y[keep]
    lower, upper, ref_t = tube_bounds(t_ref, y_ref, t, tol)
    finite = np.isfinite(y)
    viol = np.where(finite, np.maximum(lower - y, y - upper), np.inf)
    viol = np.maximum(viol, 0.0)
    bad = viol > 0
    sc.time, sc.actual, sc.reference, sc.lower, sc.upper = t, y, ref_t, lower, upper
    sc.n_samples = len(t)
    err = np.abs(y - ref_t)
    sc.max_abs_error = float(np.nanmax(err)) if len(err) and finite.any() else 0.0
    if bad.any():
        k = int(np.argmax(viol))
        sc.passed = False
        sc.n_failed = int(bad.sum())
        sc.first_failure = float(t[np.argmax(bad)])
        sc.worst_time = float(t[k])
        sc.max_violation = float(viol[k])
        sc.message = (f"{sc.n_failed} of {len(t)} samples outside the tube "
                      f"(atol {tol.atol:g}, rtol {tol.rtol:g}, dt {tol.dt:g} s); first at "
                      f"t = {sc.first_failure:.6g} s, worst {sc.max_violation:.3g} outside at "
                      f"t = {sc.worst_time:.6g} s (actual {y[k]:.6g}, reference "
                      f"{ref_t[k]:.6g}); failing in {sc.intervals()}")
    return sc


@dataclass
class ScenarioComparison:
    """Outcome of one scenario.

    Attributes
    ----------
    scenario : str
    signals : list of SignalComparison
    problems : list of str
        Failures that are not about one signal's values (missing signal,
        time range not covered).
    files : list of Path
        Diff CSV and plots written on failure.
    """

    scenario: str
    signals: list
    problems: list = field(default_factory=list)
    files: list = field(default_factory=list)

    @property
    def passed(self) -> bool:
        """True when every signal passed and there are no other problems."""
        return not self.problems and all(s.passed for s in self.signals)

    @property
    def failed_signals(self):
        """Names of the failed signals."""
        return [s.name for s in self.signals if not s.passed]

    def report(self) -> str:
        """Multi-line human-readable summary."""
        head = f"{self.scenario}: " + ("PASS" if self.passed else "FAIL")
        lines = [head + f" ({len(self.signals)} signals)"]
        lines += [f"  {p}" for p in self.problems]
        for s in self.signals:
            if not s.passed:
                lines.append(f"  {s.name}: {s.message}")
        for f in self.files:
            lines.append(f"  wrote {f}")
        return "\n".join(lines)


def compare_result(scenario, t_ref, ref, t, actual, config: ScenarioConfig):
    """Compare an actual result with a reference for every configured signal.

    Parameters
    ----------
    scenario : str
    t_ref : array_like
    ref : mapping of str to array_like
        Reference signals.
    t : array_like
    actual : mapping of str to array_like
        Actual signals.
    config : ScenarioConfig

    Returns
    -------
    ScenarioComparison
    """
    t = np.asarray(t, dtype=float)
    t_ref = np.asarray(t_ref, dtype=float)
    out = ScenarioComparison(scenario, [])
    for name in config.signals:
        tol = config.tolerances[name]
        if name not in ref:
            out.problems.append(f"signal '{name}' is missing from the reference "
                                f"(run `python -m pyharness make-references {scenario}`)")
            continue
        if name not in actual:
            out.problems.append(f"signal '{name}' is missing from the result")
            continue
        out.signals.append(compare_signal(name, t_ref, ref[name], t, actual[name], tol))
    if len(t) == 0:
        out.problems.append("the result has no samples")
    else:
        dt = min(config.tolerances[n].dt for n in config.signals)
        if t[0] > t_ref[0] + dt + 1e-12 or t[-1] < t_ref[-1] - dt - 1e-12:
            out.problems.append(f"the result covers t = {t[0]:g}..{t[-1]:g} s, the reference "
                                f"{t_ref[0]:g}..{t_ref[-1]:g} s")
    return out


# ====================================================================== files

def write_failure_files(comparison: ScenarioComparison, out_dir, units=None):
    """Write the diff CSV and one PNG per failed signal.

    Parameters
    ----------
    comparison : ScenarioComparison
    out_dir : path-like
    units : mapping of str to str, optional
        Signal units for the plot labels (from the result's JSON).

    Returns
    -------
    list of Path
    """
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    failed = [s for s in comparison.signals if not s.passed and s.time is not None]
    files = []
    if not failed and not comparison.problems:
        return files
    if failed:
        # one row per actual sample of the first failed signal's grid (all signals of a
        # result share the grid)
        t = failed[0].time
        cols = {}
        for s in failed:
            viol = np.maximum(np.maximum(s.lower - s.actual, s.actual - s.upper), 0.0)
            cols[f"{s.name}_actual"] = s.actual
            cols[f"{s.name}_reference"] = s.reference
            cols[f"{s.name}_lower"] = s.lower
            cols[f"{s.name}_upper"] = s.upper
            cols[f"{s.name}_violation"] = np.where(np.isfinite(viol), viol, np.inf)
        p = out / f"{comparison.scenario}.diff.csv"
        write_csv(p, t, cols, fmt="%.10g")
        files.append(p)
        for s in failed:
            files.append(_plot_failure(comparison.scenario, s, out,
                                       (units or {}).get(s.name, "")))
    summary = out / f"{comparison.scenario}.report.txt"
    summary.write_text(comparison.report() + "\n")
    files.append(summary)
    comparison.files = files
    return files


def _plot_failure(scenario, s: SignalComparison, out: Path, unit=""):
    return plot_tube(scenario, s, out, unit)


def plot_tube(name, s: SignalComparison, out: Path, unit="", *, labels=("reference", "actual"),
              path=None):
    """The tube plot of one compared signal: reference, tube and actual above, the
    difference and the tube's half-widths below, failing stretches shaded.

    Parameters
    ----------
    name : str
        Comparison name (title and default file name ``OUT/NAME.SIGNAL.png``).
    s : SignalComparison
    out : Path
    unit : str
    labels : (str, str)
        Legend names of the reference and the actual curve (e.g. two run names).
    path : Path, optional
        File to write instead of the default.

    Returns
    -------
    Path
    """
    ref_label, act_label = labels
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (ax, ax2) = plt.subplots(2, 1, figsize=(9, 6), sharex=True,
                                  gridspec_kw={"height_ratios": [3, 1.3]})
    ax.fill_between(s.time, s.lower, s.upper, color="tab:blue", alpha=0.25, lw=0,
                    label="tolerance tube")
    ax.plot(s.time, s.reference, color="tab:blue", lw=1.2, label=ref_label)
    ax.plot(s.time, s.actual, color="tab:red", lw=1.0, ls="--", label=act_label)
    bad = (s.actual < s.lower) | (s.actual > s.upper) | ~np.isfinite(s.actual)
    # failing stretches as shaded spans: markers on every sample would bury the curves
    idx = np.flatnonzero(bad)
    if len(idx):
        breaks = np.flatnonzero(np.diff(idx) > 1)
        starts, ends = np.r_[idx[0], idx[breaks + 1]], np.r_[idx[breaks], idx[-1]]
        for k, (a, b) in enumerate(zip(starts[:50], ends[:50])):
            for axis in (ax, ax2):
                axis.axvspan(s.time[a], s.time[b], color="tab:red", alpha=0.12, lw=0,
                             label=(f"outside the tube ({int(bad.sum())} samples)"
                                    if k == 0 and axis is ax else None))
    ax.set_ylabel(f"{s.name} [{unit}]" if unit else s.name)
    verdict = "within" if s.passed else "outside"
    ax.set_title(f"{name}: {s.name} {verdict} the tube around {ref_label}\n"
                 f"(atol {s.tolerance.atol:g}, rtol {s.tolerance.rtol:g}, "
                 f"dt {s.tolerance.dt:g} s)", fontsize=10)
    ax.legend(loc="best", fontsize=8)
    ax.grid(alpha=0.3)
    viol = np.maximum(np.maximum(s.lower - s.actual, s.actual - s.upper), 0.0)
    ax2.fill_between(s.time, s.lower - s.reference, s.upper - s.reference, color="tab:blue",
                     alpha=0.25, lw=0, label="tube around the reference")
    ax2.plot(s.time, s.actual - s.reference, color="tab:red", lw=0.9,
             label=f"{act_label} - {ref_label}")
    ax2.set_xlabel("time [s]")
    ax2.set_ylabel(f"difference [{unit}]" if unit else "difference")
    ax2.legend(loc="best", fontsize=8)
    ax2.grid(alpha=0.3)
    fig.tight_layout()
    p = Path(path) if path is not None else out / f"{name}.{s.name}.png"
    fig.savefig(p, dpi=90)
    plt.close(fig)
    return p


