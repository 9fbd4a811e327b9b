"""Reference-CSV regression of the scenario results.

Reference results live in ``tests/reference_results/<scenario>.csv`` (a
``time`` column and one column per compared signal) with a
``<scenario>.meta.json`` saying how they were produced. They are written by
``python -m pyharness make-references [--route scipy|rumoca]`` from a route
independent of the FMU under test:

``scipy``
    The NumPy/scipy equations of :mod:`pyharness.reference`, written from
    the thesis without the Modelica sources (motor and arm scenarios).
``rumoca``
    rumoca's own compilation and simulation of the same Modelica class
    (a second front end and solver; it shares only the ``.mo`` source).

The parameter values of a reference are those the scenario resolves to
(its parameter sets) on top of the top-level defaults read from the
scenario model's ``.mo`` file, so the exporter and the FMU are not consulted.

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

import json
import math
import re
from dataclasses import dataclass, field
from datetime import datetime, timezone
from pathlib import Path

import numpy as np

from . import scenarios as _sc
from .errors import ReferenceRouteError, RegressionError, ToleranceConfigError
from .results import atomic_write_text, read_csv, write_csv

__all__ = [
    "RegressionError",
    "ToleranceConfigError",
    "ReferenceRouteError",
    "Tolerance",
    "ScenarioConfig",
    "RegressionConfig",
    "SignalComparison",
    "ScenarioComparison",
    "REFERENCE_DIR",
    "TOLERANCE_FILE",
    "ROUTES",
    "load_config",
    "configured_scenarios",
    "tube_bounds",
    "compare_signal",
    "compare_result",
    "read_csv",
    "write_csv",
    "modelica_defaults",
    "reference_parameters",
    "reference_scipy",
    "reference_rumoca",
    "make_reference",
    "thin",
    "THIN_FRACTION",
    "compare_scenario",
    "write_failure_files",
]

REFERENCE_DIR = _sc.REPO_ROOT / "tests" / "reference_results"
"""Folder of the committed reference results."""

TOLERANCE_FILE = "tolerances.toml"
"""Name of the signal/tolerance configuration inside :data:`REFERENCE_DIR`."""

ROUTES = ("scipy", "rumoca")
"""Independent routes that may produce a reference."""

_MODELICA_DIR = _sc.REPO_ROOT / "modelica"

THIN_FRACTION = 0.1
"""Stored references reproduce the computed ones within this fraction of the tube."""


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
    import tomllib
    p = Path(path) if path is not None else REFERENCE_DIR / TOLERANCE_FILE
    try:
        data = tomllib.loads(p.read_text())
    except FileNotFoundError:
        raise ToleranceConfigError(f"tolerance file {p} not found") from None
    except tomllib.TOMLDecodeError as exc:
        raise ToleranceConfigError(f"{p}: {exc}") from None
    unknown = set(data) - {"defaults", "scenarios"}
    if unknown:
        raise ToleranceConfigError(f"{p}: unknown top-level keys {sorted(unknown)}")
    d = data.get("defaults", {})
    bad = set(d) - {"atol", "rtol", "dt"}
    if bad:
        raise ToleranceConfigError(f"{p} [defaults]: unknown keys {sorted(bad)}")
    defaults = Tolerance(_tol_value(d, "atol", 1e-6, "[defaults]"),
                         _tol_value(d, "rtol", 1e-3, "[defaults]"),
                         _tol_value(d, "dt", 0.0, "[defaults]"))
    scen = {}
    for name, s in data.get("scenarios", {}).items():
        where = f"{p.name} [scenarios.{name}]"
        bad = set(s) - {"signals", "route", "reference_interval", "exceptions"}
        if bad:
            raise ToleranceConfigError(f"{where}: unknown keys {sorted(bad)}")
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
            bad = set(ex) - {"signals", "atol", "rtol", "dt", "comment"}
            if bad:
                raise ToleranceConfigError(f"{ew}: unknown keys {sorted(bad)}")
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
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (ax, ax2) = plt.subplots(2, 1, figsize=(9, 6), sharex=True,
                                  gridspec_kw={"height_ratios": [3, 1.3]})
    ax.fill_between(s.time, s.lower, s.upper, color="tab:blue", alpha=0.25, lw=0,
                    label="tolerance tube")
    ax.plot(s.time, s.reference, color="tab:blue", lw=1.2, label="reference")
    ax.plot(s.time, s.actual, color="tab:red", lw=1.0, ls="--", label="actual")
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
    ax.set_title(f"{scenario}: {s.name} fails the reference tube "
                 f"(atol {s.tolerance.atol:g}, rtol {s.tolerance.rtol:g}, "
                 f"dt {s.tolerance.dt:g} s)", fontsize=10)
    ax.legend(loc="best", fontsize=8)
    ax.grid(alpha=0.3)
    viol = np.maximum(np.maximum(s.lower - s.actual, s.actual - s.upper), 0.0)
    ax2.fill_between(s.time, s.lower - s.reference, s.upper - s.reference, color="tab:blue",
                     alpha=0.25, lw=0, label="tube around the reference")
    ax2.plot(s.time, s.actual - s.reference, color="tab:red", lw=0.9,
             label="actual - reference")
    ax2.set_xlabel("time [s]")
    ax2.set_ylabel(f"difference [{unit}]" if unit else "difference")
    ax2.legend(loc="best", fontsize=8)
    ax2.grid(alpha=0.3)
    fig.tight_layout()
    p = out / f"{scenario}.{s.name}.png"
    fig.savefig(p, dpi=90)
    plt.close(fig)
    return p


# ============================================================ reference routes

_PARAM_RE = re.compile(
    r"^\s*parameter\s+[\w.]+\s+(\w+)\s*=\s*([-+0-9.eE]+|true|false)\s*(?:\"|;)", re.M)


def _model_class(scenario) -> str:
    # FMU file stems are the class names with dots replaced by underscores
    cls = scenario.fmu.replace("_", ".")
    return cls


def _model_file(cls: str) -> Path:
    return _MODELICA_DIR.joinpath(*cls.split(".")).with_suffix(".mo")


def modelica_defaults(cls: str):
    """Top-level numeric parameter defaults of a Modelica class, read from its file.

    Parameters
    ----------
    cls : str
        Full class name, e.g. ``ArmTracking.Scenarios.ArmPD``.

    Returns
    -------
    dict of str to float or bool

    Raises
    ------
    ReferenceRouteError
        If the class file does not exist.
    """
    p = _model_file(cls)
    if not p.is_file():
        raise ReferenceRouteError(f"no Modelica file {p} for class {cls}")
    out = {}
    for name, value in _PARAM_RE.findall(p.read_text()):
        out[name] = value == "true" if value in ("true", "false") else float(value)
    return out


def reference_parameters(scenario, parameter_sets=None, scenario_dir=None):
    """Parameter values a reference of ``scenario`` is computed with.

    Parameters
    ----------
    scenario : Scenario
    parameter_sets : dict, optional
    scenario_dir : path-like, optional

    Returns
    -------
    dict
        The Modelica defaults overridden by the scenario's sets and values.
    """
    sets = parameter_sets or _sc.load_parameter_sets(scenario_dir)
    values = modelica_defaults(_model_class(scenario))
    resolved, _ = _sc.resolve_parameters(scenario, sets)
    values.update(resolved)
    return values


def _grid(scenario, interval):
    n = int(round((scenario.stop_time - scenario.start_time) / interval))
    return scenario.start_time + interval * np.arange(n + 1)


def _need_zero(p, names, route):
    nz = [n for n in names if p.get(n, 0.0) != 0.0]
    if nz:
        raise ReferenceRouteError(f"the {route} route does not model {', '.join(nz)} "
                                  f"(non-zero here); use --route rumoca")


def reference_scipy(scenario, params, t):
    """Reference signals of a motor or arm scenario from :mod:`pyharness.reference`.

    Parameters
    ----------
    scenario : Scenario
    params : mapping
        Top-level parameter values (see :func:`reference_parameters`).
    t : numpy.ndarray
        Output grid [s].

    Returns
    -------
    dict of str to numpy.ndarray
        Every signal this route can give, named as the scenario model's outputs.

    Raises
    ------
    ReferenceRouteError
        For a model the route does not cover or a parameter it does not model.
    """
    from .reference.closed_loop import simulate_arm_system, simulate_motor_pd_step
    from .reference.motor import simulate_motor
    from .reference.params import ArmParams, MotorParams
    from .reference.trajectory import PickAndPlace

    p = params
    cls = _model_class(scenario).rsplit(".", 1)[-1]
    motor = MotorParams(R=p["plant_R"], L=p["plant_L"], Kb=p["plant_K"], Km=p["plant_K"],
                        Jm=p["plant_Jm"], Bm=p["plant_Bm"])
    if cls == "MotorStep":
        if p["step_startTime"] != t[0]:
            raise ReferenceRouteError("the scipy route assumes the voltage step at t = 0")
        r, t_load, tau = p["plant_r"], p["load_startTime"], p["load_tau"]
        # the load step is a discontinuity: integrate up to it and restart from there
        # so the solver cannot smear it
        pre, post = t[t < t_load], t[t >= t_load]
        a = simulate_motor(motor, p["step_v"], np.r_[pre, t_load])
        x1 = (a["i"][-1], a["w"][-1], a["theta"][-1])
        b = simulate_motor(motor, p["step_v"], post if post[0] == t_load else np.r_[t_load, post],
                           tauL=tau / r, x0=x1)
        sl = slice(0, None) if post[0] == t_load else slice(1, None)
        out = {k: np.r_[a[k][:-1], b[k][sl]] for k in ("i", "w", "theta", "tau_m")}
        return {"theta_m": out["theta"], "w_m": out["w"], "i_a": out["i"],
                "tau_m": out["tau_m"], "v": np.full_like(t, p["step_v"]),
                "tau_L": np.where(t >= t_load, tau, 0.0)}
    if cls == "MotorPDStep":
        if p["ref_startTime"] != t[0] or p["ref_riseTime"] != 0:
            raise ReferenceRouteError("the scipy route assumes an ideal reference step at t = 0")
        # riseTime = 0: the step's derivative is zero, so the PD's derivative acts on the
        # measured speed only (no impulse)
        o = simulate_motor_pd_step(motor, p["pd_Kp"], p["pd_Kd"], t, amplitude=p["ref_height"],
                                   derivative_kick=False)
        return {"theta_m": o["theta"], "w_m": o["w"], "i_a": o["i"], "tau_m": motor.Km * o["i"],
                "v": o["v"], "theta_ref": np.full_like(t, p["ref_height"])}
    if cls not in ("ArmOpenLoop", "ArmPD", "ArmCTC", "ArmCTCFFC"):
        raise ReferenceRouteError(f"the scipy route has no equations for {cls}; "
                                  f"use --route rumoca")
    _need_zero(p, ("plant_b1", "plant_b2", "plant_tauC1", "plant_tauC2", "plant_mL"), "scipy")
    arm = ArmParams(a1=p["plant_a1"], a2=p["plant_a2"], m1=p["plant_m1"], m2=p["plant_m2"],
                    I1=p["plant_I1"], I2=p["plant_I2"], g=p["plant_g"])
    gears = (p["plant_r1"], p["plant_r2"])
    if cls == "ArmOpenLoop":
        if p["step_startTime"] != t[0]:
            raise ReferenceRouteError("the scipy route assumes the voltage steps at t = 0")
        o = simulate_arm_system(t, control="open_loop", motors=motor, arm=arm,
                                gear_ratios=gears, open_loop_voltage=p["step_v"])
        sig = {k: o[k] for k in ("q1", "q2", "qm1", "qm2", "v1", "v2", "tau1", "tau2",
                                 "x_ee", "y_ee")}
        return sig
    ref = PickAndPlace(offset=p["ref_offset"], amplitude=p["ref_amplitude"],
                       startTime=p["ref_startTime"], holdTime=p["ref_holdTime"],
                       moveTime=p["ref_moveTime"], blendTime=p["ref_blendTime"])
    kw = {}
    if cls in ("ArmCTC", "ArmCTCFFC"):
        if (p["ctrl_r1"], p["ctrl_r2"]) != gears:
            raise ReferenceRouteError("the scipy route assumes the computed torque uses the "
                                      "plant's gear ratios")
        kw["computed_torque"] = ArmParams(a1=p["ctrl_a1"], a2=p["ctrl_a2"], m1=p["ctrl_m1"],
                                          m2=p["ctrl_m2"], I1=p["ctrl_I1"], I2=p["ctrl_I2"],
                                          g=p["ctrl_g"])
    if cls == "ArmCTCFFC":
        kw["feed_forward"] = MotorParams(R=p["ctrl_R"], L=p["ctrl_L"], Kb=p["ctrl_K"],
                                         Km=p["ctrl_K"], Jm=p["ctrl_Jm"], Bm=p["ctrl_Bm"])
        kw["disturbance"] = {"start_time": p["dist_startTime"],
                             "tau": (p["dist_tau1"], p["dist_tau2"])}
        # the disturbance switches on in a step: keep the solver from stepping over it
        kw["max_step"] = 0.01
    o = simulate_arm_system(t, control="pd", motors=motor, arm=arm, gear_ratios=gears,
                            Kp=p["pd_Kp"], Kd=p["pd_Kd"], references=(ref, ref), **kw)
    names = {"q1": "q1", "q2": "q2", "qm1": "qm1", "qm2": "qm2", "qm1_ref": "qm1_ref",
             "qm2_ref": "qm2_ref", "v1": "v1", "v2": "v2", "u_pd1": "u_pd1",
             "u_pd2": "u_pd2", "tau1": "tau1", "tau2": "tau2", "x_ee": "x_ee",
             "y_ee": "y_ee"}
    if cls in ("ArmCTC", "ArmCTCFFC"):
        names.update(tau_ctc1="tau_ct1", tau_ctc2="tau_ct2")
    if cls == "ArmCTCFFC":
        names.update(u_ff1="v_ff1", u_ff2="v_ff2", tau_d1="tau_d1", tau_d2="tau_d2")
    out = {k: np.asarray(o[v], dtype=float) for k, v in names.items()}
    # The reference's tau_k is the torque the gear delivers (M qdd + h + tau_d); the
    # model's tau_k output is the arm's own M qdd + h, so the disturbance comes off.
    out["tau1"] = out["tau1"] - o["tau_d1"]
    out["tau2"] = out["tau2"] - o["tau_d2"]
    return out


def reference_rumoca(scenario, params, t):
    """Reference signals from rumoca's simulation of the scenario's Modelica class.

    Parameters
    ----------
    scenario : Scenario
    params : mapping
        Top-level parameter values; every value differing from the class
        default is passed to ``Model.with_params``.
    t : numpy.ndarray
        Output grid [s] (uniform); rumoca's output is interpolated onto it.

    Returns
    -------
    dict of str to numpy.ndarray

    Raises
    ------
    ReferenceRouteError
        If rumoca is not installed or fails on the model.
    """
    try:
        import rumoca
    except ImportError:
        raise ReferenceRouteError("the rumoca route needs `pip install rumoca`") from None
    cls = _model_class(scenario)
    defaults = modelica_defaults(cls)
    changed = {k: v for k, v in params.items() if defaults.get(k) != v}
    # a fresh session per model: rumoca caches compiled classes per session
    session = rumoca.Session(roots=[str(_MODELICA_DIR)])
    try:
        model = session.load(str(_model_file(cls)), model=cls)
        if changed:
            model = model.with_params(**changed)
        dt = float(np.min(np.diff(t))) if len(t) > 1 else 1e-3
        res = model.simulate(t=(float(t[0]), float(t[-1])), dt=dt)
    except Exception as exc:  # rumoca raises its own hierarchy; report it as a route failure
        raise ReferenceRouteError(f"rumoca failed on {cls}: {type(exc).__name__}: {exc}") from exc
    tr = np.asarray(res.time, dtype=float)
    out = {}
    for name in scenario.signals:
        try:
            y = np.asarray(res[name], dtype=float)
        except (KeyError, ValueError):
            continue
        out[name] = np.interp(t, tr, y)
    return out


def thin(t, signals, eps):
    """Indices of samples that reproduce every signal by linear interpolation.

    A multi-signal Douglas-Peucker reduction: a sample is dropped when, for
    every signal, the chord between the kept neighbours passes within
    ``eps[name][i]`` of it. The first and last samples are always kept.

    Parameters
    ----------
    t : numpy.ndarray
    signals : mapping of str to numpy.ndarray
    eps : mapping of str to numpy.ndarray or float
        Allowed interpolation error per signal (pointwise or scalar).

    Returns
    -------
    numpy.ndarray
        Sorted indices of the kept samples.
    """
    n = len(t)
    if n <= 2:
        return np.arange(n)
    names = list(signals)
    ys = [np.asarray(signals[k], dtype=float) for k in names]
    es = [np.broadcast_to(np.asarray(eps[k], dtype=float), (n,)) for k in names]
    keep = np.zeros(n, dtype=bool)
    keep[[0, n - 1]] = True
    stack = [(0, n - 1)]
    while stack:
        a, b = stack.pop()
        if b - a < 2:
            continue
        tt = t[a + 1:b]
        w = (tt - t[a]) / (t[b] - t[a])
        worst, k_worst = 0.0, -1
        for y, e in zip(ys, es):
            chord = y[a] + w * (y[b] - y[a])
            ratio = np.abs(y[a + 1:b] - chord) / np.maximum(e[a + 1:b], 1e-300)
            k = int(np.argmax(ratio))
            if ratio[k] > worst:
                worst, k_worst = ratio[k], k
        if worst > 1.0:
            m = a + 1 + k_worst
            keep[m] = True
            stack.append((a, m))
            stack.append((m, b))
    return np.flatnonzero(keep)


def _versions(route):
    from .results import versions
    out = versions(["numpy", "scipy"] + (["rumoca"] if route == "rumoca" else []))
    out.pop("platform", None)
    return out


def make_reference(name, *, route=None, config=None, ref_dir=None, scenario_dir=None):
    """Compute and write the reference CSV and meta JSON of one scenario.

    Parameters
    ----------
    name : str
        Scenario name.
    route : {'scipy', 'rumoca'}, optional
        Default: the scenario's ``route`` in the tolerance file.
    config : RegressionConfig, optional
    ref_dir : path-like, optional
        Default :data:`REFERENCE_DIR`.
    scenario_dir : path-like, optional

    Returns
    -------
    Path
        The CSV written.

    Raises
    ------
    ReferenceRouteError
        If the route cannot produce every configured signal.
    """
    import time as _time
    config = config or load_config(None if ref_dir is None else Path(ref_dir) / TOLERANCE_FILE)
    sc_cfg = config.scenario(name)
    route = route or sc_cfg.route
    if route not in ROUTES:
        raise ReferenceRouteError(f"unknown route {route!r} (known: {', '.join(ROUTES)})")
    sdir = Path(scenario_dir or _sc.DEFAULT_SCENARIO_DIR)
    sets = _sc.load_parameter_sets(sdir)
    scenario = _sc.load_scenario(name, sdir, parameter_sets=sets)
    params = reference_parameters(scenario, sets)
    interval = sc_cfg.reference_interval or scenario.output_interval or 1e-3
    t = _grid(scenario, interval)
    t0 = _time.perf_counter()
    sig = (reference_scipy if route == "scipy" else reference_rumoca)(scenario, params, t)
    wall = _time.perf_counter() - t0
    missing = [s for s in sc_cfg.signals if s not in sig]
    if missing:
        raise ReferenceRouteError(f"route {route} gives no {missing} for scenario {name}")
    rdir = Path(ref_dir or REFERENCE_DIR)
    csv = rdir / f"{name}.csv"
    # Keep only the samples needed to reproduce every signal by linear interpolation
    # within a tenth of its tube: the tube then sees the reference as computed, and
    # the committed files stay small.
    eps = {k: THIN_FRACTION * (sc_cfg.tolerances[k].atol
                               + sc_cfg.tolerances[k].rtol * np.abs(sig[k]))
           for k in sc_cfg.signals}
    idx = thin(t, {k: sig[k] for k in sc_cfg.signals}, eps)
    write_csv(csv, t[idx], {k: sig[k][idx] for k in sc_cfg.signals}, names=sc_cfg.signals)
    meta = {
        "scenario": name,
        "route": route,
        "route_description": (
            "NumPy/scipy equations of pyharness.reference (solve_ivp, Radau), written from "
            "the thesis independently of the Modelica sources" if route == "scipy" else
            "rumoca's own compilation and simulation of the Modelica class"),
        "model_class": _model_class(scenario),
        "command": f"python -m pyharness make-references {name} --route {route}",
        "signals": list(sc_cfg.signals),
        "interval": interval,
        "thinning": f"{len(idx)} of {len(t)} samples kept (linear interpolation within "
                    f"{THIN_FRACTION:g} of each signal's tolerance)",
        "stop_time": scenario.stop_time,
        "parameters": {k: params[k] for k in sorted(params)},
        "versions": _versions(route),
        "wall_time_s": round(wall, 3),
        "date_utc": datetime.now(timezone.utc).isoformat(timespec="seconds"),
    }
    atomic_write_text(rdir / f"{name}.meta.json", json.dumps(meta, indent=2) + "\n")
    return csv


# ================================================================= comparison

def compare_scenario(name, *, results_dir="results", out_dir="regression_out", ref_dir=None,
                     config=None, run_missing=True, fmu_dir=None, scenario_dir=None):
    """Compare a scenario's result with its committed reference.

    Parameters
    ----------
    name : str
    results_dir : path-like
        Folder with ``NAME.csv`` (run first when missing and ``run_missing``).
    out_dir : path-like
        Where diff CSV and plots go on failure.
    ref_dir : path-like, optional
    config : RegressionConfig, optional
    run_missing : bool
    fmu_dir, scenario_dir : path-like, optional
        Passed to the runner.

    Returns
    -------
    ScenarioComparison

    Raises
    ------
    RegressionError
        If the reference or the result is missing.
    """
    rdir = Path(ref_dir or REFERENCE_DIR)
    config = config or load_config(rdir / TOLERANCE_FILE)
    cfg = config.scenario(name)
    ref_csv = rdir / f"{name}.csv"
    if not ref_csv.is_file():
        raise RegressionError(f"no reference {ref_csv} (run `python -m pyharness "
                              f"make-references {name}`)")
    res_csv = Path(results_dir) / f"{name}.csv"
    if not res_csv.is_file():
        if not run_missing:
            raise RegressionError(f"no result {res_csv}")
        from .runner import run_scenario
        run_scenario(name, out_dir=results_dir, fmu_dir=fmu_dir, scenario_dir=scenario_dir)
    t_ref, ref = read_csv(ref_csv)
    t, actual = read_csv(res_csv)
    cmp = compare_result(name, t_ref, ref, t, actual, cfg)
    if not cmp.passed:
        units = {}
        meta = res_csv.with_suffix(".json")
        if meta.is_file():
            units = json.loads(meta.read_text()).get("units") or {}
        write_failure_files(cmp, out_dir, units)
    return cmp


def configured_scenarios(config, scenario_dir=None):
    """Scenarios of the tolerance file that have a scenario file.

    Parameters
    ----------
    config : RegressionConfig
    scenario_dir : path-like, optional

    Returns
    -------
    list of str
    """
    sdir = Path(scenario_dir or _sc.DEFAULT_SCENARIO_DIR)
    present = {p.stem for p in sdir.glob("*.toml") if p.name != _sc.PARAMETER_SETS_FILE}
    return [n for n in config.scenarios if n in present]


_all_names = configured_scenarios
