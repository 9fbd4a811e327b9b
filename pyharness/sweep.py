"""Parameter sweeps over a scenario: grid or Latin hypercube, in parallel.

A sweep runs one scenario (or several, with the same design) many times with
parameter values drawn from ranges, and collects the tracking metrics of every
run into one table. Every run goes through :func:`pyharness.runner.run_scenario`,
so the runner's parameter resolution (parameter sets, scenario values,
overrides) and its pre-run checks (unknown names, negative masses, ...) apply
to each run exactly as to ``python -m pyharness run``.

Workers
-------
Each worker process extracts an FMU once, instantiates it once, and resets
it between runs (``fmi2Reset``): loading the shared library for every run is
what makes long ``simulate_fmu`` loops crash after about a thousand calls.
ctypes handles cannot be pickled, so every process keeps its own instances
in a module-level cache keyed by FMU path (per thread, so a Dask worker with
several threads never shares one instance between two runs). A run that
leaves the FMU in a state ``fmi2Reset`` refuses gets a fresh instance.

Backends: ``"processes"`` (default; ``multiprocessing`` workers, each
opening the FMUs when it starts), ``"dask"`` (``dask.distributed``; a
``LocalCluster`` unless a ``client`` is given) and ``"serial"`` (in this
process). All three give the same table. A run that does not finish within
``timeout`` seconds (an FMU call that never returns cannot be interrupted
from Python) is recorded as failed and its worker process replaced; a
worker that crashes is replaced the same way.

Sweep file (``sweeps/NAME.toml``)
---------------------------------
``scenario`` (str or list of str, required)
    Scenario name(s) in ``scenarios/`` or ``.toml`` paths. Several scenarios
    share the design: sample ``i`` has the same relative position in every
    scenario's ranges (so controllers are compared on the same plants).
``method`` (``"lhs"`` default, or ``"grid"``)
``samples`` (int > 0)
    LHS: number of samples. Grid: levels per parameter (default 3); a
    parameter with explicit ``values`` uses those levels instead.
``seed`` (int, default 0)
    Seed of the Latin hypercube.
``parameter_sets`` (list of str)
    Extra parameter sets applied to every run (as ``run --params``).
``fixed`` (table name -> number or bool)
    Values applied to every run, after the sets.
``metrics`` (list of str)
    Columns to collect (default: every tracking metric of both motors and
    the peak ``|tau|`` of each joint). Names: ``{motor}_{key}`` with motor
    ``qm1``/``qm2`` and key ``ss_hold``, ``ss_move``, ``rms``,
    ``peak_after_disturbance``, ``recovery_time``; or ``{stat}_{signal}``
    with stat ``peak_abs``, ``max``, ``min``, ``mean``, ``rms``, ``final``
    of any recorded signal.
``timeout`` (float > 0, default :data:`DEFAULT_TIMEOUT`)
    Wall time allowed for one run [s].
``description`` (str), ``out`` (str, default ``results/sweeps/NAME.csv``)
``[parameters]`` (table name -> range, required)
    ``"±30%"`` (or ``"+-30%"``, or ``{ percent = 30 }``): the scenario's own
    value (after its sets, ``parameter_sets`` and ``fixed``; else the FMU's
    default) times ``1 ± 0.30``. ``[low, high]`` (or ``{ low = .., high = .. }``):
    absolute bounds. ``{ values = [...] }``: explicit levels.

Result table
------------
CSV, one row per run, columns ``run_id, status, error, wall_time, scenario,
sample``, then the parameters, then the metrics. ``status`` is ``ok`` or
``failed``; ``error`` says why a run failed (refused by the runner's checks,
solver failure with the time reached, ...). Rows are appended and flushed as
runs finish; rerunning the same sweep skips every ``run_id`` already in the
table with the same scenario and parameter values, so an interrupted sweep
resumes where it stopped. Rows that do not belong to the current design
(changed ranges, seed or size) are dropped with a :class:`SweepWarning`.
"""

from __future__ import annotations

import csv
import io
import itertools
import math
import os
import re
import sys
import threading
import time as _time
import tomllib
import warnings
from dataclasses import dataclass, field
from pathlib import Path
from typing import Mapping

import numpy as np

from . import scenarios as _sc
from .errors import MissingFileError, SweepError, SweepWarning

__all__ = [
    "SweepError",
    "SweepWarning",
    "ParameterRange",
    "SweepSpec",
    "SweepResult",
    "BACKENDS",
    "BASE_COLUMNS",
    "TRACKING_KEYS",
    "SIGNAL_STATS",
    "DEFAULT_SWEEP_DIR",
    "DEFAULT_TIMEOUT",
    "parse_range",
    "parse_space",
    "load_sweep",
    "unit_design",
    "run_sweep",
    "run_sweep_file",
    "read_table",
    "worker_run",
    "worker_stats",
    "worker_clear_cache",
    "peak_memory_kb",
]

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


_SWEEP_KEYS = {"description", "scenario", "method", "samples", "seed", "parameter_sets",
               "fixed", "metrics", "out", "parameters", "timeout"}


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
    try:
        data = tomllib.loads(p.read_text())
    except tomllib.TOMLDecodeError as exc:
        raise SweepError(f"{p}: not valid TOML: {exc}") from None
    problems = []
    for k in sorted(set(data) - _SWEEP_KEYS):
        problems.append(f"unknown key '{k}'")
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


# ============================================================ worker side

class _Instance:
    """One extracted and instantiated FMU of a worker (a :class:`pyharness.fmu.FMUInstance`
    with the counters the sweep reports)."""

    def __init__(self, info, fmi_type):
        from .fmu import FMUInstance
        self.info = info
        self.fmi_type = fmi_type
        self.inst = FMUInstance(info, fmi_type)
        self.runs = 0
        self.dirty = False
        self.serial = _next_serial()
        _register_cleanup(self)

    @property
    def created(self):
        return self.inst.created

    @property
    def unzipdir(self):
        """Extracted folder (None once closed)."""
        return self.inst.unzipdir

    def ready(self):
        """Reset after a previous run; a fresh instance if the FMU refuses."""
        if not self.dirty:
            return
        if not self.inst.reset():
            self.serial = _next_serial()
        self.dirty = False

    def close(self):
        """Free the instance once (worker_clear_cache and the exit finalizer may both
        get here)."""
        self.inst.close()


_SERIAL = itertools.count(1)
_LOCAL = threading.local()
_PREP_LOCK = threading.Lock()
_PREPARED = {}   # (scenario path, scenario dir, fmu path, mtime) -> (scenario, sets, info)
_ALL_INSTANCES = []
_STATS_LOCK = threading.Lock()


def _next_serial():
    return next(_SERIAL)


def _register_cleanup(inst):
    # multiprocessing's finalizers run in pool and Dask worker processes too,
    # where atexit handlers do not (they leave through os._exit)
    from multiprocessing import util
    with _STATS_LOCK:
        _ALL_INSTANCES.append(inst)
    util.Finalize(inst, inst.close, exitpriority=10)


def _instances():
    d = getattr(_LOCAL, "instances", None)
    if d is None:
        d = _LOCAL.instances = {}
    return d


def _prepared(task):
    from .fmu import read_fmu
    sdir = Path(task["scenario_dir"])
    fdir = Path(task["fmu_dir"])
    spath = Path(task["scenario_path"])
    st = spath.stat()
    key0 = (str(spath), st.st_mtime_ns, str(sdir), str(fdir))
    with _PREP_LOCK:
        hit = _PREPARED.get(key0)
        if hit is not None:
            scen, sets, info, fst = hit
            try:
                now = info.path.stat()
                if (now.st_mtime_ns, now.st_size) == fst:
                    return scen, sets, info
            except FileNotFoundError:
                pass
        sets = _sc.load_parameter_sets(sdir)
        scen = _sc.load_scenario(spath, sdir, parameter_sets=sets, known_fmus=None)
        info = read_fmu(fdir / f"{scen.fmu}.fmu")
        now = info.path.stat()
        _PREPARED[key0] = (scen, sets, info, (now.st_mtime_ns, now.st_size))
        return scen, sets, info


def _instance_for(scen, info):
    key = (str(info.path), scen.fmi_type, info.sha256)
    d = _instances()
    inst = d.get(key)
    if inst is None:
        # a rebuilt FMU (new hash) replaces the old instance of the same path
        for k in [k for k in d if k[0] == key[0]]:
            d.pop(k).close()
        inst = d[key] = _Instance(info, scen.fmi_type)
    return inst


def _one_line(text):
    text = " ".join(str(text).split())
    return text if len(text) <= _ERROR_CHARS else text[:_ERROR_CHARS - 3] + "..."


def worker_run(task):
    """Run one sweep run in this process (the task function of every backend).

    Parameters
    ----------
    task : dict
        ``run_id``, ``sample``, ``scenario``, ``scenario_path``,
        ``scenario_dir``, ``fmu_dir``, ``extra_sets``, ``values`` (the
        overrides of this run: fixed values and sampled parameters),
        ``params`` (names of the swept parameters) and ``metrics``.

    Returns
    -------
    row : dict
        The table row (see :data:`BASE_COLUMNS`).
    worker : dict
        ``pid`` and ``instance`` (serial number of the FMU instance used).
    """
    from .runner import CheckError, SimulationError, run_scenario
    t0 = _time.perf_counter()
    row = {"run_id": task["run_id"], "status": "ok", "error": "", "wall_time": None,
           "scenario": task["scenario"], "sample": task["sample"]}
    row.update({p: task["values"][p] for p in task["params"]})
    row.update({m: None for m in task["metrics"]})
    serial = None
    inst = None
    try:
        scen, sets, info = _prepared(task)
        inst = _instance_for(scen, info)
        inst.ready()
        serial = inst.serial
        try:
            res = run_scenario(scen, overrides=task["values"],
                               extra_sets=tuple(task["extra_sets"]), write=False,
                               parameter_sets=sets, fmu_info=info, instance=inst.inst)
        finally:
            inst.runs += 1
        row.update(_compute_metrics(res, task["metrics"]))
        inst.dirty = True
    except CheckError as exc:
        # refused before the FMU was touched: the instance stays clean
        row["status"], row["error"] = "failed", _one_line(f"refused: {exc}")
    except SimulationError as exc:
        if inst is not None:
            inst.dirty = True
        row["status"], row["error"] = "failed", _one_line(f"simulation failed: {exc}")
    except Exception as exc:  # any other failure of one run must not end the sweep
        if inst is not None:
            inst.dirty = True
        row["status"], row["error"] = "failed", _one_line(f"{type(exc).__name__}: {exc}")
    row["wall_time"] = _time.perf_counter() - t0
    return row, {"pid": os.getpid(), "instance": serial}


def peak_memory_kb():
    """Peak and current resident set size of this process.

    Returns
    -------
    dict
        ``vmhwm_kb`` (peak RSS) and ``vmrss_kb`` (current RSS); from
        ``/proc/self/status`` where present, else ``resource.getrusage``
        (peak only).
    """
    out = {"vmhwm_kb": None, "vmrss_kb": None}
    try:
        with open("/proc/self/status") as f:
            for line in f:
                if line.startswith(("VmHWM:", "VmRSS:")):
                    key, val = line.split(":", 1)
                    out[key.lower() + "_kb"] = int(val.split()[0])
    except OSError:
        import resource
        peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
        out["vmhwm_kb"] = peak // 1024 if sys.platform == "darwin" else peak
    return out


def worker_stats():
    """The FMU instances of this process and its memory.

    Returns
    -------
    dict
        ``pid``, ``vmhwm_kb``, ``vmrss_kb`` and ``instances``: a list with,
        for each cached FMU instance, ``fmu`` (path), ``fmi_type``, ``runs``
        and ``created`` (how many times it had to be instantiated).
    """
    with _STATS_LOCK:
        live = [i for i in _ALL_INSTANCES if getattr(i, "unzipdir", None)]
        cached = {id(i) for d in [_instances()] for i in d.values()}
        inst = [{"fmu": str(i.info.path), "fmi_type": i.fmi_type, "runs": i.runs,
                 "created": i.created, "cached_in_this_thread": id(i) in cached}
                for i in live]
    return {"pid": os.getpid(), **peak_memory_kb(), "instances": inst}


def worker_clear_cache():
    """Free this process's FMU instances (their extracted folders are deleted).

    Returns
    -------
    int
        Number of instances freed.
    """
    with _STATS_LOCK:
        insts = list(_ALL_INSTANCES)
        _ALL_INSTANCES.clear()
    for i in insts:
        i.close()
    _instances().clear()
    with _PREP_LOCK:
        _PREPARED.clear()
    return len(insts)


def _init_process_worker(tasks):
    """Initializer of the process pool: ignore Ctrl-C, open the FMUs once."""
    import signal
    # the parent handles Ctrl-C: it stops submitting and records what finished
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    for task in tasks:
        try:
            scen, _, info = _prepared(task)
            _instance_for(scen, info)
        except Exception:
            pass  # the run itself reports the problem in its row


# ============================================================ the table

def _fmt(v):
    if v is None:
        return ""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return repr(v) if math.isfinite(v) else ("nan" if v != v else repr(v))
    return str(v)


def _parse_cell(col, text):
    if col in ("status", "error", "scenario"):
        return text
    if col in ("run_id", "sample"):
        return int(text)
    if text == "":
        return None
    if text in ("true", "false"):
        return text == "true"
    return float(text)


def read_table(path):
    """Read a sweep table.

    A last line cut off by an interruption (no final newline) is ignored.

    Parameters
    ----------
    path : path-like

    Returns
    -------
    columns : list of str
    rows : list of dict
        Values typed: ``run_id``/``sample`` int, metrics and parameters float
        (``None`` where empty), the rest str.
    """
    text = Path(path).read_text()
    if text and not text.endswith("\n"):
        text = text[:text.rfind("\n") + 1]
    reader = csv.reader(io.StringIO(text))
    try:
        columns = next(reader)
    except StopIteration:
        return [], []
    rows = []
    for rec in reader:
        if len(rec) != len(columns):
            continue  # a damaged line is treated as not finished
        try:
            rows.append({c: _parse_cell(c, x) for c, x in zip(columns, rec)})
        except ValueError:
            continue
    return columns, rows


def _write_rows_atomic(path, columns, rows):
    from .results import atomic_write
    path.parent.mkdir(parents=True, exist_ok=True)
    with atomic_write(path) as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(columns)
        for r in rows:
            w.writerow([_fmt(r.get(c)) for c in columns])


@dataclass
class SweepResult:
    """The table of a sweep and how it was produced.

    Attributes
    ----------
    path : Path
        The CSV table.
    columns : list of str
    rows : list of dict
        Every run of the design, sorted by ``run_id`` (typed as in
        :func:`read_table`).
    params : list of str
    metrics : list of str
    skipped : int
        Runs found finished in the table and not redone.
    executed : int
        Runs done by this call.
    pending : int
        Runs of the design still missing (``max_runs`` or an interruption).
    workers : dict
        pid -> ``{"runs": n, "instances": set of instance serial numbers}``
        of the runs done by this call.
    wall_time : float
        Of this call [s].
    parquet_path : Path or None
    """

    path: Path
    columns: list
    rows: list
    params: list
    metrics: list
    skipped: int = 0
    executed: int = 0
    pending: int = 0
    workers: dict = field(default_factory=dict)
    wall_time: float = 0.0
    parquet_path: Path | None = None

    @property
    def n_ok(self):
        """Number of successful runs."""
        return sum(r["status"] == "ok" for r in self.rows)

    @property
    def failed(self):
        """The rows of failed runs."""
        return [r for r in self.rows if r["status"] != "ok"]

    def column(self, name, status="ok"):
        """One column as a float array.

        Parameters
        ----------
        name : str
        status : str or None
            Only rows with this status (``None``: all rows).

        Returns
        -------
        numpy.ndarray
            ``nan`` where the value is missing.
        """
        return np.array([np.nan if r.get(name) is None else r[name] for r in self.rows
                         if status is None or r["status"] == status], dtype=float)

    def to_pandas(self):
        """The table as a ``pandas.DataFrame``.

        Raises
        ------
        ImportError
            If pandas is not installed (it is optional).
        """
        try:
            import pandas as pd
        except ImportError:
            raise ImportError("SweepResult.to_pandas() needs pandas, which is not "
                              "installed; use SweepResult.rows or .column()") from None
        return pd.DataFrame(self.rows, columns=self.columns)


# ============================================================ planning

@dataclass
class _Plan:
    tasks: list
    columns: list
    params: list
    metrics: list


def _scenario_path(name, sdir):
    p = Path(name)
    if p.suffix == ".toml":
        return p.resolve()
    q = sdir / f"{name}.toml"
    if not q.is_file():
        # let the scenario loader produce its message with close names
        _sc.load_scenario(name, sdir, known_fmus=None)
    return q.resolve()


def _plan(scenarios, ranges, n, method, seed, extra_sets, fixed, metrics, sdir, fdir):
    from .fmu import check_run, default_value as _default, read_fmu
    if isinstance(scenarios, str) or not isinstance(scenarios, (list, tuple)):
        scenarios = [scenarios]
    if not scenarios:
        raise SweepError("no scenario given")
    sets = _sc.load_parameter_sets(sdir)
    names = [r.name for r in ranges]
    if len(set(names)) != len(names):
        raise SweepError(f"parameters swept twice: {sorted({x for x in names if names.count(x) > 1})}")
    clash = sorted(set(names) & set(fixed))
    if clash:
        raise SweepError(f"parameters both swept and fixed: {', '.join(clash)}")
    u = unit_design(ranges, n, method, seed)
    loaded = []
    problems = []
    for s in scenarios:
        spath = _scenario_path(s, sdir)
        scen = _sc.load_scenario(spath, sdir, parameter_sets=sets, known_fmus=None)
        info = read_fmu(fdir / f"{scen.fmu}.fmu")
        base, _ = _sc.resolve_parameters(scen, sets, extra_sets=tuple(extra_sets),
                                         overrides=dict(fixed))
        nominal = {}
        for r in ranges:
            if r.name in base:
                nominal[r.name] = base[r.name]
            elif r.name in info.variables:
                nominal[r.name] = _default(info.variables[r.name])
            else:
                nominal[r.name] = None
        # the runner's own checks on the nominal point: unknown names, unsettable
        # or out-of-range fixed values stop the sweep before any run
        probe = dict(fixed)
        probe.update({k: (v if v is not None else 0.0) for k, v in nominal.items()})
        issues = [p for p in check_run(info, probe, scen.signals, scen.inputs)
                  if not any(p.startswith(f"parameter '{k}' = ") for k in names)]
        problems += [f"scenario '{scen.name}': {p}" for p in issues]
        for r in ranges:
            if r.name not in info.variables:
                continue  # already reported as unknown, with its close matches
            try:
                r.bounds(nominal[r.name])
            except SweepError as exc:
                problems.append(f"scenario '{scen.name}': {exc}")
        loaded.append((scen, spath, nominal))
    if metrics is None:
        per = [_default_metrics(sc) for sc, _, _ in loaded]
        metrics = [m for m in per[0] if all(m in p for p in per[1:])]
    else:
        metrics = list(metrics)
        for sc, _, _ in loaded:
            for m in metrics:
                problems += _metric_problems(m, sc)
    bad_cols = sorted(set(names) & (set(BASE_COLUMNS) | set(metrics)))
    if bad_cols:
        problems.append(f"parameter names clash with table columns: {', '.join(bad_cols)}")
    if problems:
        raise SweepError("; ".join(dict.fromkeys(problems)))

    tasks = []
    for k, (scen, spath, nominal) in enumerate(loaded):
        for i, point in enumerate(u):
            values = dict(fixed)
            values.update({r.name: r.value_at(float(x), nominal[r.name])
                           for r, x in zip(ranges, point)})
            tasks.append({"run_id": k * len(u) + i, "sample": i, "scenario": scen.name,
                          "scenario_path": str(spath), "scenario_dir": str(sdir),
                          "fmu_dir": str(fdir), "extra_sets": list(extra_sets),
                          "values": values, "params": names, "metrics": metrics})
    columns = list(BASE_COLUMNS) + names + metrics
    return _Plan(tasks, columns, names, metrics)


def _same_run(row, task):
    if row.get("scenario") != task["scenario"] or row.get("sample") != task["sample"]:
        return False
    for p in task["params"]:
        a, b = row.get(p), task["values"][p]
        if a is None or not math.isclose(float(a), float(b), rel_tol=1e-12, abs_tol=1e-300):
            return False
    return True


def _resume(path, plan, retry_failed):
    """Rows already done, and whether the table must be rewritten first."""
    if not path.is_file() or path.stat().st_size == 0:
        return {}, True
    raw = path.read_text()
    columns, rows = read_table(path)
    by_id = {t["run_id"]: t for t in plan.tasks}
    done, stale = {}, 0
    for r in rows:
        t = by_id.get(r.get("run_id"))
        if t is None or not _same_run(r, t) or r["run_id"] in done:
            stale += 1
            continue
        if retry_failed and r["status"] != "ok":
            continue
        done[r["run_id"]] = r
    if stale:
        warnings.warn(f"{path}: {stale} row(s) do not belong to this sweep's design "
                      f"(changed ranges, seed, size or scenario) and were dropped",
                      SweepWarning, stacklevel=3)
    rewrite = (stale > 0 or columns != plan.columns or len(done) != len(rows)
               or not raw.endswith("\n"))
    return done, rewrite


# ============================================================ execution

def _progress(total, show, desc):
    if show is None:
        show = total >= 10
    try:
        from tqdm import tqdm
    except ImportError:  # optional: no bar without tqdm
        tqdm = None
    if not show or tqdm is None:
        class _Null:
            def update(self, k=1):
                pass

            def set_postfix_str(self, s):
                pass

            def close(self):
                pass
        return _Null()
    return tqdm(total=total, desc=desc, unit="run", dynamic_ncols=True, file=sys.stderr)


def _failed_row(task, error, wall):
    row = {"run_id": task["run_id"], "status": "failed", "error": _one_line(error),
           "wall_time": wall, "scenario": task["scenario"], "sample": task["sample"]}
    row.update({p: task["values"][p] for p in task["params"]})
    row.update({m: None for m in task["metrics"]})
    return row


def _process_worker_main(conn, warm):
    """Body of a worker process: open the FMUs once, then run tasks until told to stop."""
    _init_process_worker(warm)
    try:
        conn.send("ready")
        while True:
            try:
                task = conn.recv()
            except EOFError:
                break
            if task is None:
                break
            conn.send(worker_run(task))
    finally:
        worker_clear_cache()
        conn.close()


class _ProcWorker:
    def __init__(self, ctx, warm):
        self.conn, child = ctx.Pipe()
        self.proc = ctx.Process(target=_process_worker_main, args=(child, warm), daemon=True)
        self.proc.start()
        child.close()
        self.task = None
        self.started = 0.0
        self.ready = False

    def assign(self, task):
        self.task, self.started = task, _time.monotonic()
        self.conn.send(task)

    def kill(self):
        self.proc.kill()
        self.proc.join(5)
        self.conn.close()

    def stop(self):
        try:
            self.conn.send(None)
        except (OSError, ValueError):
            pass  # already gone
        self.proc.join(10)
        if self.proc.is_alive():
            self.proc.kill()
            self.proc.join(5)
        self.conn.close()


def _iter_processes(tasks, workers, timeout):
    """Run tasks on worker processes; a run past ``timeout`` costs its worker.

    A hung FMU call cannot be interrupted from Python, so the parent kills
    the process that runs it (and likewise survives a worker that crashes)
    and starts a fresh one; the run is recorded as failed.
    """
    import multiprocessing as mp
    from collections import deque
    from multiprocessing.connection import wait
    # forkserver: workers never inherit this process's FMU instances or threads
    method = "forkserver" if "forkserver" in mp.get_all_start_methods() else "spawn"
    ctx = mp.get_context(method)
    warm = list({t["scenario_path"]: t for t in tasks}.values())
    queue = deque(tasks)
    pool = []
    try:
        for _ in range(min(workers, len(queue))):
            w = _ProcWorker(ctx, warm)
            pool.append(w)
            w.assign(queue.popleft())
        while any(w.task is not None for w in pool):
            busy = [w for w in pool if w.task is not None]
            wait_for = None
            if timeout is not None:
                now = _time.monotonic()
                wait_for = max(0.0, min(w.started + timeout - now for w in busy)) + 0.01
            wait([w.conn for w in busy] + [w.proc.sentinel for w in busy], timeout=wait_for)
            for i, w in enumerate(pool):
                if w.task is None:
                    continue
                out = None
                while out is None and w.conn.poll():
                    try:
                        out = w.conn.recv()
                    except (EOFError, OSError):
                        break
                    if out == "ready":
                        w.ready, out = True, None
                if out is None:
                    elapsed = _time.monotonic() - w.started
                    if not w.proc.is_alive() and not w.ready:
                        # not a problem of this run: every run would fail the same way
                        raise SweepError(f"a worker process failed to start (exit code "
                                         f"{w.proc.exitcode}); its traceback is on stderr")
                    if not w.proc.is_alive():
                        code = w.proc.exitcode
                        out = (_failed_row(w.task, f"worker process died during this run "
                                                   f"(exit code {code})", elapsed),
                               {"pid": w.proc.pid, "instance": None})
                    elif timeout is not None and elapsed > timeout:
                        out = (_failed_row(w.task, f"timeout: no result after {timeout:g} s "
                                                   f"(the FMU call did not return; worker "
                                                   f"killed)", elapsed),
                               {"pid": w.proc.pid, "instance": None})
                    else:
                        continue
                    w.kill()
                    w = pool[i] = _ProcWorker(ctx, warm)
                else:
                    w.task = None
                yield out
                w.task = None
                if queue:
                    w.assign(queue.popleft())
    finally:
        for w in pool:
            if w.task is not None:
                w.kill()  # interrupted: an unfinished run is redone on resume
            else:
                w.stop()


def _dask_task(task, timeout):
    """Dask task: :func:`worker_run` under a watchdog that ends a hung worker."""
    timer = None
    if timeout is not None:
        # a hung FMU call cannot be interrupted; losing the worker process is the
        # only way out (its nanny starts a fresh one, the client sees KilledWorker)
        timer = threading.Timer(timeout, os._exit, args=(75,))
        timer.daemon = True
        timer.start()
    try:
        return worker_run(task)
    finally:
        if timer is not None:
            timer.cancel()


def _iter_dask(tasks, workers, client, timeout):
    import dask
    from dask.distributed import as_completed
    own = None
    if client is None:
        import logging
        from dask.distributed import Client, LocalCluster
        # no retries of a run whose worker died, and one task per worker at a
        # time, so that a hung run never takes an innocent queued run with it
        with dask.config.set({"distributed.scheduler.allowed-failures": 0,
                              "distributed.scheduler.worker-saturation": 1.0}):
            cluster = LocalCluster(n_workers=workers, processes=True, threads_per_worker=1,
                                   dashboard_address=None, silence_logs=logging.ERROR)
            own = client = Client(cluster)
    started = _time.monotonic()
    futures = {client.submit(_dask_task, t, timeout, pure=False): t for t in tasks}
    try:
        for f in as_completed(list(futures)):
            try:
                yield f.result()
            except Exception as exc:  # KilledWorker and the like: the run failed
                yield (_failed_row(futures[f], f"worker died during this run (timeout "
                                               f"after {timeout} s or a crash): "
                                               f"{type(exc).__name__}: {exc}",
                                   _time.monotonic() - started),
                       {"pid": None, "instance": None})
    finally:
        client.cancel(list(futures))
        if own is not None:
            cluster = own.cluster
            own.close()
            cluster.close()


def run_sweep(scenario, space, *, n=None, method="lhs", seed=0, backend="processes",
              workers=2, out=None, client=None, name=None, extra_sets=(), fixed=None,
              metrics=None, fmu_dir=None, scenario_dir=None, progress=None,
              max_runs=None, retry_failed=False, parquet=False, callback=None,
              timeout=DEFAULT_TIMEOUT):
    """Run a parameter sweep and write its table.

    Parameters
    ----------
    scenario : str or sequence of str
        Scenario name(s) or ``.toml`` path(s); several share the design.
    space : mapping of str to range spec
        See :func:`parse_range`.
    n : int, optional
        LHS: number of samples (required); grid: levels per parameter
        (default 3).
    method : {"lhs", "grid"}
    seed : int
        Seed of the Latin hypercube.
    backend : {"processes", "dask", "serial"}
    workers : int
        Processes (or Dask workers of the ``LocalCluster`` made here).
    out : path-like, optional
        The CSV table; default ``results/sweeps/NAME.csv``.
    client : dask.distributed.Client, optional
        Use this cluster (``backend="dask"``) instead of a new ``LocalCluster``.
    name : str, optional
        Default file name; default ``SCENARIO_METHOD``.
    extra_sets : sequence of str
        Parameter sets applied to every run (as ``run --params``).
    fixed : mapping, optional
        Values applied to every run.
    metrics : sequence of str, optional
        Metric columns (module docstring); default tracking metrics and peak
        joint torques.
    fmu_dir, scenario_dir : path-like, optional
    progress : bool, optional
        Progress bar on stderr; default when 10 or more runs are to be done.
    max_runs : int, optional
        Do at most this many of the missing runs (the rest on a later call).
    retry_failed : bool
        Redo runs recorded as failed instead of keeping them.
    parquet : bool
        Also write ``NAME.parquet`` at the end (needs pyarrow).
    callback : callable, optional
        Called with each row after it is written (e.g. to stop a sweep).
    timeout : float or None
        Wall time allowed for one run [s]; past it the run is recorded as
        failed and its worker process replaced (``processes``, ``dask``). Not
        enforced by the ``serial`` backend, which has no process to give up.

    Returns
    -------
    SweepResult

    Raises
    ------
    SweepError
        Bad space, backend, metric, unknown parameter name or a fixed value
        the runner refuses; raised before any run.
    """
    t_start = _time.perf_counter()
    if backend not in BACKENDS:
        raise SweepError(f"backend must be one of {', '.join(BACKENDS)}, got {backend!r}")
    if isinstance(workers, bool) or not isinstance(workers, int) or workers < 1:
        raise SweepError(f"workers must be an integer >= 1, got {workers!r}")
    if timeout is not None and not (_is_number(timeout) and timeout > 0):
        raise SweepError(f"timeout must be a number > 0 or None, got {timeout!r}")
    if n is None:
        if method == "lhs":
            raise SweepError("an LHS sweep needs the number of samples n")
        n = 3
    if parquet:
        try:
            import pyarrow  # noqa: F401
        except ImportError:
            raise SweepError("parquet=True needs pyarrow, which is not installed") from None
    sdir = Path(scenario_dir or _sc.DEFAULT_SCENARIO_DIR).resolve()
    fdir = Path(fmu_dir or _sc.DEFAULT_FMU_DIR).resolve()
    ranges = parse_space(space)
    plan = _plan(scenario, ranges, n, method, seed, tuple(extra_sets), dict(fixed or {}),
                 metrics, sdir, fdir)
    if out is None:
        stem = name or "_".join(([scenario] if isinstance(scenario, str)
                                 else [Path(s).stem for s in scenario]) + [method])
        out = _sc.REPO_ROOT / "results" / "sweeps" / f"{stem}.csv"
    path = Path(out)
    path.parent.mkdir(parents=True, exist_ok=True)

    done, rewrite = _resume(path, plan, retry_failed)
    if rewrite:
        _write_rows_atomic(path, plan.columns, sorted(done.values(),
                                                      key=lambda r: r["run_id"]))
    n_before = len(done)
    pending = [t for t in plan.tasks if t["run_id"] not in done]
    if max_runs is not None:
        pending = pending[:max(0, int(max_runs))]
    workers_seen = {}
    executed = 0
    bar = _progress(len(pending), progress, f"sweep {path.stem}")
    n_failed = 0

    def record(f, row, winfo):
        nonlocal executed, n_failed
        csv.writer(f, lineterminator="\n").writerow([_fmt(row.get(c)) for c in plan.columns])
        f.flush()
        done[row["run_id"]] = row
        executed += 1
        n_failed += row["status"] != "ok"
        w = workers_seen.setdefault(winfo["pid"], {"runs": 0, "instances": set()})
        w["runs"] += 1
        if winfo["instance"] is not None:
            w["instances"].add(winfo["instance"])
        bar.update(1)
        if n_failed:
            bar.set_postfix_str(f"{n_failed} failed")
        if callback is not None:
            callback(dict(row))

    try:
        with open(path, "a", newline="") as f:
            if pending:
                if backend == "serial":
                    source = (worker_run(t) for t in pending)
                elif backend == "processes":
                    source = _iter_processes(pending, workers, timeout)
                else:
                    source = _iter_dask(pending, workers, client, timeout)
                try:
                    for row, winfo in source:
                        record(f, row, winfo)
                finally:
                    source.close()
    finally:
        bar.close()

    rows = sorted((_typed(r, plan) for r in done.values()), key=lambda r: r["run_id"])
    if executed and len(done) == len(plan.tasks):
        # rows were appended in completion order; a finished table reads in run order
        _write_rows_atomic(path, plan.columns, rows)
    result = SweepResult(path=path, columns=plan.columns, rows=rows, params=plan.params,
                         metrics=plan.metrics, skipped=n_before, executed=executed,
                         pending=len(plan.tasks) - len(done), workers=workers_seen,
                         wall_time=_time.perf_counter() - t_start)
    if parquet:
        result.parquet_path = _write_parquet(path)
    return result


def _typed(row, plan):
    # rows from workers carry Python values already; rows read back are typed too
    return {c: row.get(c) for c in plan.columns}


def _write_parquet(path):
    import pyarrow.csv as pacsv
    import pyarrow.parquet as pq
    target = path.with_suffix(".parquet")
    pq.write_table(pacsv.read_csv(str(path)), str(target))
    return target


def run_sweep_file(path, *, backend="processes", workers=2, out=None, client=None,
                   fmu_dir=None, scenario_dir=None, progress=None, max_runs=None,
                   retry_failed=False, parquet=False, callback=None, timeout=None):
    """Run the sweep of a sweep file.

    Parameters
    ----------
    path : path-like
        The ``.toml`` file (or its name in ``sweeps/``).
    backend, workers, out, client, fmu_dir, scenario_dir, progress, max_runs,
    retry_failed, parquet, callback, timeout
        As for :func:`run_sweep`; ``out`` and ``timeout`` override the file's.

    Returns
    -------
    SweepResult
    """
    spec = load_sweep(path)
    if out is None and spec.out is not None:
        out = Path(spec.out)
        if not out.is_absolute():
            out = _sc.REPO_ROOT / out
    sdir = scenario_dir
    if sdir is None and spec.path is not None:
        # scenario paths in the file are relative to the repository, names to scenarios/
        sdir = _sc.DEFAULT_SCENARIO_DIR
    scen = [s if Path(s).suffix != ".toml" or Path(s).is_absolute()
            else str(_sc.REPO_ROOT / s) for s in spec.scenarios]
    return run_sweep(scen if len(scen) > 1 else scen[0],
                     {r.name: r for r in spec.ranges}, n=spec.samples, method=spec.method,
                     seed=spec.seed, backend=backend, workers=workers, out=out,
                     client=client, name=spec.name, extra_sets=spec.parameter_sets,
                     fixed=spec.fixed, metrics=spec.metrics, fmu_dir=fmu_dir,
                     scenario_dir=sdir, progress=progress, max_runs=max_runs,
                     retry_failed=retry_failed, parquet=parquet, callback=callback,
                     timeout=spec.timeout if timeout is None else timeout)
