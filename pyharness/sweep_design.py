"""Sweep designs: parameter ranges, the unit design (grid or Latin hypercube),
sweep files and the metrics a sweep collects.

Part of :mod:`pyharness.sweep` (which re-exports its public names).
"""

from __future__ import annotations

import itertools
import math
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Mapping

import numpy as np

from . import scenarios as _sc
from .errors import MissingFileError, SweepError
from .tomlfile import INTEGER, NUMBER, check_keys, merge_problems, read_toml

__all__ = ["BACKENDS", "BASE_COLUMNS", "TRACKING_KEYS", "SIGNAL_STATS", "DEFAULT_SWEEP_DIR",
           "DEFAULT_TIMEOUT", "ParameterRange", "parse_range", "parse_space", "unit_design",
           "SweepSpec", "load_sweep"]

BACKENDS = ("processes", "dask", "serial")
"""Accepted values of ``backend``."""

BASE_COLUMNS = ("run_id", "status", "error", "wall_time", "scenario", "sample")
"""First columns of every sweep table."""

TRACKING_KEYS = ("ss_hold", "ss_move", "rms", "peak_after_disturbance", "recovery_time")
"""Per-motor keys of :class:`pyharness.metrics.MotorMetrics` collected by sweeps."""

SIGNAL_STATS = ("peak_abs", "max", "min", "mean", "rms", "final")
"""Statistics of a recorded signal usable as ``{stat}_{signal}`` metrics."""

DEFAULT_SWEEP_DIR = _sc.REPO_ROOT / "sweeps"
_MOTORS = ("qm1", "qm2")
DEFAULT_TIMEOUT = 300.0
"""Default wall time allowed for one run [s] (a 10 s arm scenario takes < 1 s)."""
_ERROR_CHARS = 600  # a solver failure carries the FMU log tail; keep the table readable


# ================================================================ the space

@dataclass(frozen=True)
class ParameterRange:
    """The range of one swept parameter.

    Attributes
    ----------
    name : str
    percent : float or None
        Relative half-width in percent (``±percent`` around the nominal).
    low, high : float or None
        Absolute bounds.
    values : tuple of float or None
        Explicit levels.
    """

    name: str
    percent: float | None = None
    low: float | None = None
    high: float | None = None
    values: tuple | None = None

    def bounds(self, nominal):
        """Absolute ``(low, high)`` for a nominal value.

        Parameters
        ----------
        nominal : float or None

        Returns
        -------
        (float, float)
        """
        if self.values is not None:
            return min(self.values), max(self.values)
        if self.percent is not None:
            if nominal is None or nominal == 0:
                raise SweepError(f"parameter '{self.name}': a ±{self.percent:g}% range needs "
                                 f"a non-zero nominal value (got {nominal!r}); give "
                                 f"[low, high] instead")
            a, b = nominal * (1 - self.percent / 100), nominal * (1 + self.percent / 100)
            return min(a, b), max(a, b)
        return self.low, self.high

    def value_at(self, u, nominal):
        """The parameter value at unit coordinate ``u`` in [0, 1].

        Explicit levels are picked by the bin ``u`` falls into.
        """
        if self.values is not None:
            k = min(int(u * len(self.values)), len(self.values) - 1)
            return float(self.values[k])
        lo, hi = self.bounds(nominal)
        return float(lo + u * (hi - lo))


_PCT_RE = re.compile(r"^\s*(?:±|\+-|\+/-)\s*([0-9]*\.?[0-9]+(?:[eE][-+]?\d+)?)\s*%\s*$")


def _is_number(x):
    return isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)


def parse_range(name, spec):
    """Parse one range of a sweep space.

    Parameters
    ----------
    name : str
    spec : str, sequence or mapping
        ``"±30%"``, ``"+-30%"``, ``{"percent": 30}``, ``[low, high]``,
        ``{"low": a, "high": b}`` or ``{"values": [...]}``.

    Returns
    -------
    ParameterRange

    Raises
    ------
    SweepError
    """
    if isinstance(spec, ParameterRange):
        return spec
    where = f"parameter '{name}'"
    if isinstance(spec, str):
        m = _PCT_RE.match(spec)
        if not m:
            raise SweepError(f"{where}: cannot read range {spec!r} (expected e.g. '±30%', "
                             f"[low, high] or {{values = [...]}})")
        return _percent(name, float(m.group(1)))
    if isinstance(spec, Mapping):
        keys = set(spec)
        if keys == {"percent"}:
            if not _is_number(spec["percent"]):
                raise SweepError(f"{where}: 'percent' must be a number")
            return _percent(name, float(spec["percent"]))
        if keys == {"low", "high"}:
            return _absolute(name, spec["low"], spec["high"])
        if keys == {"values"}:
            vals = spec["values"]
            if (isinstance(vals, (str, bytes)) or not hasattr(vals, "__len__") or not vals
                    or not all(_is_number(v) for v in vals)):
                raise SweepError(f"{where}: 'values' must be a non-empty array of numbers")
            return ParameterRange(name, values=tuple(float(v) for v in vals))
        raise SweepError(f"{where}: a range table has exactly one of 'percent', "
                         f"'low'+'high' or 'values' (got keys {sorted(keys)})")
    if isinstance(spec, (list, tuple)) and len(spec) == 2:
        return _absolute(name, spec[0], spec[1])
    raise SweepError(f"{where}: cannot read range {spec!r} (expected e.g. '±30%', "
                     f"[low, high] or {{values = [...]}})")


def _percent(name, pct):
    if not 0 <= pct < 100:
        raise SweepError(f"parameter '{name}': percent must be in [0, 100), got {pct:g}")
    return ParameterRange(name, percent=pct)


def _absolute(name, lo, hi):
    if not (_is_number(lo) and _is_number(hi)):
        raise SweepError(f"parameter '{name}': [low, high] must be two finite numbers, "
                         f"got {[lo, hi]!r}")
    if lo > hi:
        raise SweepError(f"parameter '{name}': low {lo!r} > high {hi!r}")
    return ParameterRange(name, low=float(lo), high=float(hi))


def parse_space(space):
    """Parse a whole sweep space.

    Parameters
    ----------
    space : mapping of str to range spec

    Returns
    -------
    list of ParameterRange
        In the order of ``space``.
    """
    if not isinstance(space, Mapping) or not space:
        raise SweepError("the sweep space must be a non-empty table of parameter ranges")
    return [parse_range(k, v) for k, v in space.items()]


def unit_design(ranges, n, method="lhs", seed=0):
    """Sample points in the unit cube of the ranges.

    Parameters
    ----------
    ranges : sequence of ParameterRange
    n : int
        LHS: number of samples; grid: levels per parameter without ``values``.
    method : {"lhs", "grid"}
    seed : int

    Returns
    -------
    numpy.ndarray
        Shape ``(samples, len(ranges))``, entries in [0, 1].
    """
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 1:
        raise SweepError(f"number of samples must be an integer >= 1, got {n!r}")
    d = len(ranges)
    if method == "lhs":
        from scipy.stats import qmc
        try:
            sampler = qmc.LatinHypercube(d, rng=seed)
        except TypeError:  # scipy < 1.15 calls it seed
            sampler = qmc.LatinHypercube(d, seed=seed)
        return sampler.random(int(n))
    if method == "grid":
        axes = []
        for r in ranges:
            k = len(r.values) if r.values is not None else int(n)
            # bin centres for explicit levels, so that value_at() picks each level once
            axes.append((np.arange(k) + 0.5) / k if r.values is not None
                        else (np.linspace(0.0, 1.0, k) if k > 1 else np.array([0.5])))
        return np.array(list(itertools.product(*axes)), dtype=float).reshape(-1, d)
    raise SweepError(f"method must be 'lhs' or 'grid', got {method!r}")


# ============================================================ sweep files

@dataclass(frozen=True)
class SweepSpec:
    """A parsed sweep file (see the module docstring).

    Attributes
    ----------
    name : str
    scenarios : tuple of str
    ranges : tuple of ParameterRange
    method : str
    samples : int
    seed : int
    parameter_sets : tuple of str
    fixed : dict
    metrics : tuple of str or None
    out : str or None
    description : str
    path : Path or None
    timeout : float
    """

    name: str
    scenarios: tuple
    ranges: tuple
    method: str = "lhs"
    samples: int = 3
    seed: int = 0
    parameter_sets: tuple = ()
    fixed: Mapping = field(default_factory=dict)
    metrics: tuple | None = None
    out: str | None = None
    description: str = ""
    path: Path | None = None
    timeout: float = 300.0


_SWEEP_KEYS = {"description": str, "scenario": (str, list), "method": str, "samples": INTEGER,
               "seed": INTEGER, "parameter_sets": list, "fixed": dict, "metrics": list,
               "out": str, "parameters": dict, "timeout": NUMBER}
"""Schema of a sweep file's top level (:func:`pyharness.tomlfile.check_keys`)."""


def load_sweep(path):
    """Read and check a sweep file.

    Parameters
    ----------
    path : path-like
        A ``.toml`` file, or a name looked up in ``sweeps/``.

    Returns
    -------
    SweepSpec

    Raises
    ------
    SweepError
        Listing every problem of the file.
    FileNotFoundError
    """
    p = Path(path)
    if p.suffix != ".toml" and not p.is_file():
        p = DEFAULT_SWEEP_DIR / f"{path}.toml"
    if not p.is_file():
        raise MissingFileError(f"{p}: no such sweep file")
    data = read_toml(p, SweepError)
    schema = check_keys(data, _SWEEP_KEYS)
    problems = []
    scen = data.get("scenario")
    if isinstance(scen, str):
        scen = [scen]
    if not (isinstance(scen, list) and scen and all(isinstance(s, str) for s in scen)):
        problems.append("key 'scenario': expected a scenario name or an array of names")
    method = data.get("method", "lhs")
    if method not in ("lhs", "grid"):
        problems.append(f"key 'method': expected 'lhs' or 'grid', got {method!r}")
    samples = data.get("samples", 3 if method == "grid" else None)
    if isinstance(samples, bool) or not isinstance(samples, int) or samples < 1:
        problems.append(f"key 'samples': expected an integer >= 1, got {samples!r}")
    seed = data.get("seed", 0)
    if isinstance(seed, bool) or not isinstance(seed, int):
        problems.append(f"key 'seed': expected an integer, got {seed!r}")
    sets = data.get("parameter_sets", [])
    if not (isinstance(sets, list) and all(isinstance(s, str) for s in sets)):
        problems.append("key 'parameter_sets': expected an array of strings")
    fixed = data.get("fixed", {})
    if not isinstance(fixed, dict) or not all(
            _is_number(v) or isinstance(v, bool) for v in fixed.values()):
        problems.append("key 'fixed': expected a table of numbers or booleans")
    metrics = data.get("metrics")
    if metrics is not None and not (isinstance(metrics, list) and metrics
                                    and all(isinstance(m, str) for m in metrics)):
        problems.append("key 'metrics': expected a non-empty array of strings")
    timeout = data.get("timeout", DEFAULT_TIMEOUT)
    if not (_is_number(timeout) and timeout > 0):
        problems.append(f"key 'timeout': expected a number > 0, got {timeout!r}")
    out = data.get("out")
    if out is not None and not isinstance(out, str):
        problems.append("key 'out': expected a string")
    ranges = []
    params = data.get("parameters")
    if not isinstance(params, dict) or not params:
        problems.append("table 'parameters': required, one range per swept parameter")
    else:
        for k, v in params.items():
            try:
                ranges.append(parse_range(k, v))
            except SweepError as exc:
                problems.append(str(exc))
    problems = merge_problems(schema, problems)
    if problems:
        raise SweepError(f"{p}: " + "; ".join(problems))
    return SweepSpec(name=p.stem, scenarios=tuple(scen), ranges=tuple(ranges),
                     method=method, samples=int(samples), seed=int(seed),
                     parameter_sets=tuple(sets), fixed=dict(fixed),
                     metrics=tuple(metrics) if metrics else None, out=out,
                     description=str(data.get("description", "")), path=p,
                     timeout=float(timeout))


# ============================================================ metrics

def _metric_kind(name):
    """``("tracking", motor, key)`` or ``("signal", stat, signal)`` or None."""
    for motor in _MOTORS:
        for key in TRACKING_KEYS:
            if name == f"{motor}_{key}":
                return ("tracking", motor, key)
    for stat in sorted(SIGNAL_STATS, key=len, reverse=True):
        if name.startswith(stat + "_") and len(name) > len(stat) + 1:
            return ("signal", stat, name[len(stat) + 1:])
    return None


def _default_metrics(scenario):
    out = []
    if scenario.metrics.get("trajectory") == "pick_and_place":
        out += [f"{m}_{k}" for m in _MOTORS for k in TRACKING_KEYS
                if m in scenario.signals and f"{m}_ref" in scenario.signals]
    out += [f"peak_abs_{s}" for s in ("tau1", "tau2") if s in scenario.signals]
    return out


def _metric_problems(name, scenario):
    kind = _metric_kind(name)
    if kind is None:
        return [f"metric '{name}': not a tracking metric ({', '.join(TRACKING_KEYS)} of "
                f"{'/'.join(_MOTORS)}) nor {{stat}}_{{signal}} with stat in "
                f"{', '.join(SIGNAL_STATS)}"]
    if kind[0] == "tracking":
        motor = kind[1]
        if scenario.metrics.get("trajectory") != "pick_and_place":
            return [f"metric '{name}': scenario '{scenario.name}' has no tracking metrics "
                    f"(no [metrics] trajectory = \"pick_and_place\")"]
        if motor not in scenario.signals or f"{motor}_ref" not in scenario.signals:
            return [f"metric '{name}': scenario '{scenario.name}' does not record "
                    f"{motor} and {motor}_ref"]
        return []
    if kind[2] not in scenario.signals:
        return [f"metric '{name}': signal '{kind[2]}' is not recorded by scenario "
                f"'{scenario.name}'"]
    return []


def _compute_metrics(result, names):
    tm = (result.metadata.get("metrics") or {}).get("motors", {})
    out = {}
    for name in names:
        kind = _metric_kind(name)
        if kind[0] == "tracking":
            v = tm.get(kind[1], {}).get(kind[2])
        else:
            x = result.signals[kind[2]]
            stat = kind[1]
            if stat == "peak_abs":
                v = np.max(np.abs(x))
            elif stat == "max":
                v = np.max(x)
            elif stat == "min":
                v = np.min(x)
            elif stat == "mean":
                v = np.mean(x)
            elif stat == "final":
                v = x[-1]
            else:
                from .metrics import rms_error
                v = rms_error(result.time, x)
        out[name] = None if v is None else float(v)
    return out


