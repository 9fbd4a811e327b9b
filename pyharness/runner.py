"""Run one scenario on fmpy and write its results.

:func:`run_scenario` resolves the parameter values of a scenario, checks them
against the FMU's ``modelDescription.xml`` *before* simulating (names exist
and are settable, signals exist, physical quantities are in range), runs
``fmpy.simulate_fmu`` with a logger that keeps the FMU's messages, and writes
``DIR/NAME.csv`` and ``DIR/NAME.json`` through a temporary file and a
rename, so that results of runs already finished are never left half written.

Range rule
----------
A parameter is a *positive quantity* when its unit (or declared type) is a
mass ``kg``, inertia ``kg.m2``, resistance ``Ohm`` or inductance ``H``, or a
length (unit ``m`` with a declared type ``...Length`` or a link-length name
such as ``plant_a1``); without a unit the name decides (suffix ``R``, ``L``,
``Jm``, ``I1``, ``m1``, ``mL``, ``a1`` after the last ``_``). Negative values
are always refused; zero is refused unless the FMU's own default is zero (an
optional quantity such as a payload mass ``plant_mL = 0``). Declared
``min``/``max`` attributes are enforced as well, and values must be finite.
"""

from __future__ import annotations

import difflib
import hashlib
import json
import math
import os
import platform
import re
import sys
import tempfile
import time as _time
from dataclasses import dataclass, field
from datetime import datetime, timezone
from pathlib import Path
from typing import Mapping

import numpy as np

from . import scenarios as _sc
from .scenarios import Scenario, ScenarioError

__all__ = [
    "CheckError",
    "SimulationError",
    "FMUNotFoundError",
    "Result",
    "FMUInfo",
    "read_fmu",
    "tunable_parameters",
    "check_run",
    "run_scenario",
    "LogCollector",
    "write_results",
    "file_sha256",
    "POSITIVE_UNITS",
]


class CheckError(ScenarioError):
    """A run was refused before simulating (unknown name, bad value)."""


class SimulationError(RuntimeError):
    """The simulation of a scenario failed.

    Attributes
    ----------
    scenario : str
    time_reached : float
        Last communication point the solver completed [s].
    log : list of str
        The FMU's log messages (``status category: message``).
    """

    def __init__(self, scenario, time_reached, stop_time, cause, log):
        self.scenario = scenario
        self.time_reached = time_reached
        self.stop_time = stop_time
        self.cause = cause
        self.log = list(log)
        tail = " | ".join(self.log[-5:]) if self.log else "(no FMU log messages)"
        super().__init__(f"scenario '{scenario}' failed at t = {time_reached:.6g} s "
                         f"(of {stop_time:g} s): {cause}; FMU log: {tail}")


class FMUNotFoundError(FileNotFoundError):
    """The FMU a scenario names does not exist."""


POSITIVE_UNITS = {"kg": "mass", "kg.m2": "inertia", "Ohm": "resistance",
                  "H": "inductance"}
"""Units of quantities that must be positive (lengths are handled apart)."""

_NAME_QUANTITY = [
    (re.compile(r"^(R\d*)$"), "resistance"),
    (re.compile(r"^(L\d*)$"), "inductance"),
    (re.compile(r"^(J\w*|I\d*)$"), "inertia"),
    (re.compile(r"^(m\d*|mL)$"), "mass"),
    (re.compile(r"^(a\d+|length\w*)$"), "length"),
]


def file_sha256(path) -> str:
    """SHA-256 hex digest of a file.

    Parameters
    ----------
    path : path-like

    Returns
    -------
    str
    """
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for chunk in iter(lambda: f.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()


# ------------------------------------------------------------ FMU contents

@dataclass(frozen=True)
class FMUInfo:
    """What the harness needs to know of an FMU.

    Attributes
    ----------
    path : Path
    sha256 : str
    model_description : fmpy.model_description.ModelDescription
    variables : dict
        Name -> fmpy ``ScalarVariable``.
    """

    path: Path
    sha256: str
    model_description: object
    variables: Mapping[str, object]

    @property
    def generation_tool(self) -> str:
        """``generationTool`` attribute of the model description."""
        return self.model_description.generationTool or ""


def read_fmu(path) -> FMUInfo:
    """Read an FMU's model description and hash.

    Parameters
    ----------
    path : path-like

    Returns
    -------
    FMUInfo

    Raises
    ------
    FMUNotFoundError
        If the file does not exist.
    """
    import fmpy
    p = Path(path)
    if not p.is_file():
        raise FMUNotFoundError(f"FMU {p} not found (build it with `make fmus`)")
    md = fmpy.read_model_description(str(p), validate=False)
    return FMUInfo(p, file_sha256(p), md, {v.name: v for v in md.modelVariables})


def _unit(var) -> str:
    if var.unit:
        return var.unit
    dt = var.declaredType
    return (getattr(dt, "unit", None) or "") if dt is not None else ""


def _float(s):
    try:
        return float(s)
    except (TypeError, ValueError):
        return None


def _quantity(var):
    """Name of the positive physical quantity of ``var``, or None."""
    unit = _unit(var)
    if unit in POSITIVE_UNITS:
        return POSITIVE_UNITS[unit]
    suffix = var.name.rsplit("_", 1)[-1]
    dt_name = getattr(var.declaredType, "name", "") or ""
    if unit == "m":
        if dt_name.endswith("Length") or re.match(r"^(a\d+|length\w*)$", suffix):
            return "length"
        return None
    if unit:
        return None
    for pattern, quantity in _NAME_QUANTITY:
        if pattern.match(suffix):
            return quantity
    return None


def tunable_parameters(info: FMUInfo):
    """The FMU's settable parameters.

    Parameters
    ----------
    info : FMUInfo

    Returns
    -------
    list of dict
        ``name``, ``start``, ``unit``, ``description``, ``variability``,
        ``min``, ``max``, in model-description order.
    """
    out = []
    for v in info.variables.values():
        if v.causality == "parameter":
            out.append({"name": v.name, "start": v.start, "unit": _unit(v),
                        "description": v.description or "", "variability": v.variability,
                        "min": v.min, "max": v.max})
    return out


def _close(name, candidates):
    m = difflib.get_close_matches(name, list(candidates), n=3, cutoff=0.6)
    if not m:  # case-insensitive second chance: `plant_r` vs `plant_R`
        low = {c.lower(): c for c in candidates}
        m = [low[x] for x in difflib.get_close_matches(name.lower(), list(low), n=3,
                                                        cutoff=0.6)]
    return ", ".join(f"'{x}'" for x in m)


def check_run(info: FMUInfo, values: Mapping, signals, inputs=None):
    """Check a run against the FMU before simulating.

    Parameters
    ----------
    info : FMUInfo
    values : mapping
        Parameter name -> value to set.
    signals : sequence of str
        Variables to record.
    inputs : mapping, optional
        Input name -> ``{"time": [...], "values": [...]}``.

    Returns
    -------
    list of str
        Every problem; empty when the run may start.
    """
    problems = []
    variables = info.variables
    params = [n for n, v in variables.items() if v.causality in ("parameter", "input")]
    for name, value in values.items():
        var = variables.get(name)
        if var is None:
            close = _close(name, params)
            problems.append(f"unknown parameter '{name}'"
                            + (f" (close matches: {close})" if close else " (no close match)"))
            continue
        if var.causality == "calculatedParameter":
            problems.append(f"parameter '{name}' is a calculatedParameter (derived from "
                            f"other parameters) and cannot be set")
            continue
        if var.causality not in ("parameter", "input") or var.variability == "constant":
            problems.append(f"'{name}' is not settable (causality {var.causality}, "
                            f"variability {var.variability})")
            continue
        problems += _check_value(var, value)
    for s in signals:
        if s not in variables:
            close = _close(s, [n for n, v in variables.items()
                               if v.causality in ("output", "local")])
            problems.append(f"unknown signal '{s}'"
                            + (f" (close matches: {close})" if close else " (no close match)"))
    for name, spec in (inputs or {}).items():
        var = variables.get(name)
        if var is None or var.causality != "input":
            cands = [n for n, v in variables.items() if v.causality == "input"]
            close = _close(name, cands)
            problems.append(f"unknown input '{name}'"
                            + (f" (close matches: {close})" if close else
                               f" (the FMU's inputs: {', '.join(cands) or 'none'})"))
    times = {tuple(spec["time"]) for spec in (inputs or {}).values()}
    if len(times) > 1:
        problems.append("inputs: every input must use the same 'time' array")
    return problems


def _check_value(var, value):
    name, t = var.name, var.type
    if t == "Boolean":
        return [] if isinstance(value, bool) else [
            f"parameter '{name}' is Boolean, got {value!r}"]
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return [f"parameter '{name}' is {t}, got {value!r}"]
    if t in ("Integer", "Enumeration") and float(value) != int(value):
        return [f"parameter '{name}' is {t}, got non-integer {value!r}"]
    if not math.isfinite(value):
        return [f"parameter '{name}' = {value!r} is not finite"]
    unit = _unit(var)
    ustr = f" {unit}" if unit else ""
    problems = []
    q = _quantity(var)
    if q is not None:
        default = _float(var.start)
        if value < 0 or (value == 0 and default != 0):
            problems.append(f"parameter '{name}' = {value!r}{ustr} refused: {q} must be "
                            + ("> 0" if default != 0 else ">= 0"))
    lo, hi = _float(var.min), _float(var.max)
    if lo is not None and value < lo:
        problems.append(f"parameter '{name}' = {value!r}{ustr} is below its min {lo!r}")
    if hi is not None and value > hi:
        problems.append(f"parameter '{name}' = {value!r}{ustr} is above its max {hi!r}")
    return problems


# ------------------------------------------------------------------ result

@dataclass
class Result:
    """Recorded signals and metadata of one run.

    Attributes
    ----------
    scenario : str
    time : numpy.ndarray
    signals : dict of str to numpy.ndarray
        One array per recorded signal, same length as ``time``.
    metadata : dict
        What goes into ``NAME.json``.
    csv_path, json_path : Path or None
        Where the result was written, if it was.
    """

    scenario: str
    time: np.ndarray
    signals: dict
    metadata: dict = field(default_factory=dict)
    csv_path: Path | None = None
    json_path: Path | None = None

    def __getitem__(self, name):
        return self.time if name == "time" else self.signals[name]

    def to_pandas(self):
        """Return a ``pandas.DataFrame`` with a ``time`` column.

        Raises
        ------
        ImportError
            If pandas is not installed (it is optional).
        """
        try:
            import pandas as pd
        except ImportError:
            raise ImportError("Result.to_pandas() needs pandas, which is not installed; "
                              "use Result.signals (numpy arrays) instead") from None
        return pd.DataFrame({"time": self.time, **self.signals})


class _LogCollector:
    """fmi2 logger callback keeping the FMU's messages.

    Public as :data:`LogCollector` for callers that instantiate an FMU
    themselves and pass it to :func:`run_scenario` (``fmu_instance=``): the
    logger is bound at instantiation, so they own the collector.
    """

    _STATUS = {0: "OK", 1: "Warning", 2: "Discard", 3: "Error", 4: "Fatal", 5: "Pending"}

    def __init__(self):
        self.messages = []

    def __call__(self, env, instance_name, status, category, message):
        def txt(b):
            return b.decode(errors="replace") if isinstance(b, bytes) else str(b)
        self.messages.append(f"{self._STATUS.get(status, status)} {txt(category)}: "
                             f"{txt(message)}")


LogCollector = _LogCollector


def _versions():
    import importlib.metadata as im
    out = {"python": sys.version.split()[0], "platform": platform.platform()}
    for pkg in ("fmpy", "numpy", "scipy"):
        try:
            out[pkg] = im.version(pkg)
        except im.PackageNotFoundError:
            out[pkg] = None
    return out


def _input_array(inputs):
    if not inputs:
        return None
    names = list(inputs)
    t = np.asarray(inputs[names[0]]["time"], dtype=float)
    arr = np.zeros(len(t), dtype=[("time", "f8")] + [(n, "f8") for n in names])
    arr["time"] = t
    for n in names:
        arr[n] = inputs[n]["values"]
    return arr


def _coerce(var, value):
    if var.type in ("Integer", "Enumeration"):
        return int(value)
    if var.type == "Boolean":
        return bool(value)
    return float(value)


def run_scenario(scenario, *, overrides=None, extra_sets=(), out_dir=None, fmu_dir=None,
                 scenario_dir=None, write=True, parameter_sets=None, fmu_info=None,
                 fmu_instance=None, unzipdir=None, fmu_log=None):
    """Run one scenario and (by default) write its CSV and JSON.

    Parameters
    ----------
    scenario : Scenario or str
        A loaded scenario, or its name in ``scenario_dir``.
    overrides : mapping, optional
        Parameter values applied last (``--set``).
    extra_sets : sequence of str, optional
        Parameter sets applied after the scenario's own (``--params``).
    out_dir : path-like, optional
        Result folder; default ``results/``.
    fmu_dir : path-like, optional
        Folder of the FMUs; default ``fmus/``.
    scenario_dir : path-like, optional
        Folder of the scenario files; default ``scenarios/``.
    write : bool
        Write ``NAME.csv`` and ``NAME.json``.
    parameter_sets : dict, optional
        Already loaded parameter sets; default read from ``scenario_dir``.
    fmu_info : FMUInfo, optional
        Already read FMU (skips hashing and parsing it again for every run
        of a sweep); default read from ``fmu_dir``.
    fmu_instance : fmpy FMU instance, optional
        An instantiated FMU of ``fmu_info`` to reuse; the caller resets it
        between runs and frees it. Requires ``unzipdir``.
    unzipdir : path-like, optional
        Folder the FMU was extracted into (for ``fmu_instance``).
    fmu_log : LogCollector, optional
        The collector the instance was instantiated with; its ``messages``
        are cleared at the start of the run.

    Returns
    -------
    Result

    Raises
    ------
    CheckError
        Unknown or unsettable parameter, unknown signal or input, or an
        out-of-range value; raised before the simulation starts.
    SimulationError
        The solver or the model failed; nothing is written.
    FMUNotFoundError
        The FMU file is missing.
    """
    import fmpy

    sdir = Path(scenario_dir or _sc.DEFAULT_SCENARIO_DIR)
    fdir = Path(fmu_dir or _sc.DEFAULT_FMU_DIR)
    sets = parameter_sets if parameter_sets is not None else _sc.load_parameter_sets(sdir)
    if not isinstance(scenario, Scenario):
        scenario = _sc.load_scenario(scenario, sdir, parameter_sets=sets,
                                     known_fmus=_sc.known_fmu_stems(fdir) or None)
    info = fmu_info if fmu_info is not None else read_fmu(fdir / f"{scenario.fmu}.fmu")
    if fmu_instance is not None and unzipdir is None:
        raise ValueError("run_scenario: fmu_instance needs the unzipdir it was extracted to")
    values, origin = _sc.resolve_parameters(scenario, sets, extra_sets=tuple(extra_sets),
                                            overrides=overrides)
    problems = check_run(info, values, scenario.signals, scenario.inputs)
    if problems:
        raise CheckError(problems, source=f"scenario '{scenario.name}'")

    md = info.model_description
    de = md.defaultExperiment
    rtol = scenario.relative_tolerance or (de.tolerance if de and de.tolerance else None)
    interval = scenario.output_interval or (de.stepSize if de and de.stepSize else None)
    rtol = float(rtol) if rtol is not None else None
    interval = float(interval) if interval is not None else None
    start_values = {k: _coerce(info.variables[k], v) for k, v in values.items()}
    calculated = [n for n, v in info.variables.items()
                  if v.causality == "calculatedParameter" and v.type == "Real"]
    outputs = list(scenario.signals) + [c for c in calculated if c not in scenario.signals]

    if fmu_log is not None:
        log = fmu_log
        log.messages.clear()
    else:
        log = _LogCollector()
    reached = [scenario.start_time]

    def step_finished(t, recorder):
        reached[0] = t
        return True

    t0 = _time.perf_counter()
    try:
        # with an instance, fmpy extracts nothing when given the unzipped folder
        res = fmpy.simulate_fmu(
            str(unzipdir if fmu_instance is not None else info.path), validate=False,
            start_time=scenario.start_time,
            stop_time=scenario.stop_time, relative_tolerance=rtol,
            output_interval=interval, fmi_type=scenario.fmi_type,
            start_values=start_values, output=outputs,
            input=_input_array(scenario.inputs), logger=log,
            step_finished=step_finished, model_description=md, fmu_instance=fmu_instance)
    except Exception as exc:  # fmpy raises plain Exception subclasses from the solver
        raise SimulationError(scenario.name, reached[0], scenario.stop_time,
                              f"{type(exc).__name__}: {exc}", log.messages) from exc
    wall = _time.perf_counter() - t0
    if len(res) == 0 or res["time"][-1] < scenario.stop_time - 1e-9 * max(1.0, scenario.stop_time):
        last = float(res["time"][-1]) if len(res) else reached[0]
        raise SimulationError(scenario.name, last, scenario.stop_time,
                              "the simulation stopped early", log.messages)

    t = np.array(res["time"], dtype=float)
    signals = {s: np.array(res[s], dtype=float) for s in scenario.signals}
    all_params = {}
    for v in info.variables.values():
        if v.causality == "parameter":
            all_params[v.name] = start_values.get(v.name, _default(v))
    calc_values = {c: float(res[c][0]) for c in calculated}

    meta = {
        "scenario": scenario.name,
        "description": scenario.description,
        "scenario_file": str(scenario.path) if scenario.path else None,
        "fmu": {
            "file": info.path.name,
            "sha256": info.sha256,
            "exporter": info.generation_tool,
            "generation_date": md.generationDateAndTime,
            "model_name": md.modelName,
            "guid": md.guid,
            "fmi_version": md.fmiVersion,
        },
        "solver": {
            "interface": scenario.interface,
            "fmi_type": scenario.fmi_type,
            "integrator": "CVode (fmpy)" if scenario.interface == "me" else "FMU internal",
            "start_time": scenario.start_time,
            "stop_time": scenario.stop_time,
            "relative_tolerance": rtol,
            "output_interval": interval,
        },
        "parameter_sets": list(scenario.parameter_sets) + list(extra_sets),
        "overrides": dict(overrides or {}),
        "parameters": all_params,
        "parameter_origin": {k: origin.get(k, "fmu default") for k in all_params},
        "calculated_parameters": calc_values,
        "signals": list(scenario.signals),
        "units": {s: _unit(info.variables[s]) for s in scenario.signals},
        "n_samples": int(len(t)),
        "versions": _versions(),
        "wall_time_s": wall,
        "timestamp_utc": datetime.now(timezone.utc).isoformat(timespec="seconds"),
        "fmu_log": log.messages[-50:],
        "metrics": None,
    }
    result = Result(scenario.name, t, signals, meta)
    if scenario.metrics.get("trajectory") == "pick_and_place":
        from .metrics import tracking_metrics
        band = scenario.metrics.get("band")
        meta["metrics"] = tracking_metrics(t, signals, all_params, band=band).as_dict()
    if write:
        write_results(result, out_dir or _sc.REPO_ROOT / "results")
    return result


def _default(var):
    if var.start is None:
        return None
    if var.type == "Boolean":
        return str(var.start).lower() in ("true", "1")
    if var.type in ("Integer", "Enumeration"):
        return int(var.start)
    if var.type == "String":
        return var.start
    return float(var.start)


def _atomic_write(path: Path, text: str):
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "w", newline="") as f:
            f.write(text)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        # leave no temporary behind, whatever interrupted the write
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def _json_default(o):
    if isinstance(o, np.generic):
        return o.item()
    if isinstance(o, np.ndarray):
        return o.tolist()
    raise TypeError(f"not JSON serialisable: {type(o).__name__}")


def _json_clean(o):
    # JSON has no NaN/inf: write them as null
    if isinstance(o, float) and not math.isfinite(o):
        return None
    if isinstance(o, dict):
        return {k: _json_clean(v) for k, v in o.items()}
    if isinstance(o, (list, tuple)):
        return [_json_clean(v) for v in o]
    return o


def write_results(result: Result, out_dir):
    """Write ``NAME.csv`` and ``NAME.json`` atomically.

    Parameters
    ----------
    result : Result
    out_dir : path-like
        Created if needed.

    Returns
    -------
    (Path, Path)
        CSV and JSON paths (also stored on ``result``).
    """
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    names = list(result.signals)
    data = np.column_stack([result.time] + [result.signals[n] for n in names])
    lines = [",".join(["time"] + names)]
    lines += [",".join(repr(float(x)) for x in row) for row in data]
    csv_text = "\n".join(lines) + "\n"
    csv_path, json_path = out / f"{result.scenario}.csv", out / f"{result.scenario}.json"
    _atomic_write(csv_path, csv_text)
    meta = dict(result.metadata)
    meta["csv_file"] = csv_path.name
    meta["csv_sha256"] = hashlib.sha256(csv_text.encode()).hexdigest()
    _atomic_write(json_path, json.dumps(_json_clean(meta), indent=2, default=_json_default)
                  + "\n")
    result.csv_path, result.json_path = csv_path, json_path
    result.metadata = meta
    return csv_path, json_path
