"""Run one scenario and write its results.

:func:`run_scenario` resolves the parameter values of a scenario, checks them
against the FMU's ``modelDescription.xml`` *before* simulating (names exist
and are settable, signals exist, physical quantities are in range: see
:mod:`pyharness.fmu`), runs it -- a Co-Simulation run without inputs through
the harness's own loop (:mod:`pyharness.cs_loop`: the values fmpy would
record, at a fraction of its cost per output point), Model Exchange and runs
with inputs through ``fmpy.simulate_fmu`` -- with a logger that keeps the
FMU's messages, and writes ``DIR/NAME.csv`` and ``DIR/NAME.json`` as one
unit through :func:`pyharness.results.write_results`.

The FMU helpers (:func:`read_fmu`, :func:`check_run`, :class:`LogCollector`)
and the result helpers (:class:`Result`, :func:`write_results`) are
re-exported here from :mod:`pyharness.fmu` and :mod:`pyharness.results`.
"""

from __future__ import annotations

import time as _time
from pathlib import Path

import numpy as np

from . import cs_loop
from . import scenarios as _sc
from .errors import CheckError, FMUNotFoundError, SimulationError
from .fmu import (POSITIVE_UNITS, FMUInfo, FMUInstance, LogCollector, StateSampler, check_model,
                  check_run, coerce_value, default_value, file_sha256, read_fmu,
                  tunable_parameters, variable_unit)
from .results import MAX_RESULT_VALUES, Result, check_formats, fmu_metadata, timestamp, versions, write_results
from .scenarios import Scenario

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
    "MAX_RESULT_VALUES",
    "MAX_RUN_SECONDS",
    "SECONDS_PER_SAMPLE",
    "estimate_run",
]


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


def outputs_of(scenario, info):
    """Variables a run of ``scenario`` records: its signals, then the FMU's
    calculated Real parameters (read once, at the start)."""
    calculated = [n for n, v in info.variables.items()
                  if v.causality == "calculatedParameter" and v.type == "Real"]
    return list(scenario.signals) + [c for c in calculated if c not in scenario.signals]


SECONDS_PER_SAMPLE = 20e-6
"""Wall time of one output sample of the cheapest run measured (motor_step: 24 us per sample
at 1 ms, 6 columns; the arm scenarios take 50-230 us): the floor of a run's time estimate."""

MAX_RUN_SECONDS = 3600.0
"""A run estimated to take longer is refused before it starts (``max_seconds`` /
``run --max-time`` allow it)."""


def _measured_cost(previous):
    """Seconds per output sample measured by an earlier result JSON (None if unknown)."""
    import json
    try:
        meta = json.loads(Path(previous).read_text(encoding="utf-8"))
        wall, n = float(meta["wall_time_s"]), int(meta["n_samples"])
    except (OSError, ValueError, KeyError, TypeError):
        return None
    return wall / n if n > 0 and wall > 0 else None


def estimate_run(scenario, interval, n_columns, previous=None):
    """Size and duration of a run, estimated from its output grid before it starts.

    Parameters
    ----------
    scenario : Scenario
    interval : float or None
        Output interval [s] (None: fmpy's 500 steps).
    n_columns : int
        Recorded columns besides ``time``.
    previous : path-like, optional
        An earlier result JSON of the same run: its measured seconds per sample
        replace :data:`SECONDS_PER_SAMPLE` when larger.

    Returns
    -------
    dict
        ``samples``, ``values`` (samples times columns), ``seconds`` (estimated wall
        time), ``per_sample`` [s] and ``source`` (where the per-sample cost comes from).
    """
    span = scenario.stop_time - scenario.start_time
    n = span / interval + 1 if interval else 501  # fmpy's default grid: 500 steps
    per, source = SECONDS_PER_SAMPLE, "the cheapest run measured"
    measured = _measured_cost(previous) if previous is not None else None
    if measured is not None and measured > per:
        per, source = measured, f"measured by {previous}"
    return {"samples": n, "values": n * (n_columns + 1), "seconds": n * per,
            "per_sample": per, "source": source}


def _duration_text(seconds):
    if seconds >= 3600:
        return f"{seconds / 3600:.3g} h"
    return f"{seconds / 60:.3g} min" if seconds >= 60 else f"{seconds:.3g} s"


def _check_size(scenario, interval, n_columns, max_values, max_seconds=None, previous=None):
    span = scenario.stop_time - scenario.start_time
    where = str(scenario.path) if scenario.path else f"scenario '{scenario.name}'"
    if interval is not None and interval > span:
        raise CheckError([f"output interval {interval:g} s is longer than the run "
                          f"({span:g} s)"], source=where)
    est = estimate_run(scenario, interval, n_columns, previous)
    n, values = est["samples"], est["values"]
    problems = []
    if max_seconds is not None and est["seconds"] > max_seconds:
        problems.append(f"the run would take about {_duration_text(est['seconds'])} "
                        f"({n:.3g} output samples to t = {scenario.stop_time:g} s at "
                        f"{est['per_sample'] * 1e6:.3g} us each, {est['source']}), more "
                        f"than the {_duration_text(max_seconds)} allowed: raise "
                        f"output_interval or lower the stop time, or allow it with "
                        f"--max-time SECONDS (max_seconds= in Python)")
    if max_values is not None and values > max_values:
        problems.append(f"the run would record {n:.3g} samples of {n_columns + 1} columns "
                        f"({values * 8 / 1e9:.3g} GB in memory, about "
                        f"{values * 20 / 1e9:.3g} GB of CSV), more than the "
                        f"{max_values:.3g} values allowed: raise output_interval or "
                        f"record fewer signals")
    if problems:
        raise CheckError(problems, source=where)
    return est


def _with_changes(scenario, signals, stop_time):
    import dataclasses
    import math
    where = str(scenario.path) if scenario.path else f"scenario '{scenario.name}'"
    changes = {}
    if signals is not None:
        sig = tuple(signals)
        if not sig or len(set(sig)) != len(sig) or "time" in sig:
            raise CheckError(["signals: give one or more distinct variable names (not "
                              "'time')"], source=where)
        changes["signals"] = sig
    if stop_time is not None:
        if isinstance(stop_time, bool) or not isinstance(stop_time, (int, float)) \
                or not math.isfinite(stop_time) or stop_time <= scenario.start_time:
            raise CheckError([f"stop time {stop_time!r} must be a number after the start "
                              f"time {scenario.start_time:g} s"], source=where)
        changes["stop_time"] = float(stop_time)
    return dataclasses.replace(scenario, **changes)


def run_scenario(scenario, *, overrides=None, extra_sets=(), out_dir=None, fmu_dir=None,
                 scenario_dir=None, write=True, parameter_sets=None, fmu_info=None,
                 instance=None, name=None, fmu_instance=None, unzipdir=None, fmu_log=None,
                 max_values=MAX_RESULT_VALUES, signals=None, stop_time=None,
                 formats=("csv",), max_seconds=MAX_RUN_SECONDS):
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
    instance : pyharness.fmu.FMUInstance, optional
        An instance of ``fmu_info`` to reuse (a sweep's worker); the caller
        resets it between runs and closes it. Its log is cleared first.
    name : str, optional
        Name of the result (file stem of its CSV and JSON); default the
        scenario's name.
    fmu_instance : fmpy FMU instance, optional
        The older form of ``instance``: an instantiated fmpy FMU of
        ``fmu_info``. Requires ``unzipdir``.
    unzipdir : path-like, optional
        Folder the FMU was extracted into (for ``fmu_instance``).
    fmu_log : LogCollector, optional
        The collector the instance was instantiated with; its ``messages``
        are cleared at the start of the run.
    max_values : int or None
        Refuse a run whose result would hold more values (samples times
        columns) than this; None: no limit.
    signals : sequence of str, optional
        Record these variables instead of the scenario's ``signals`` (any
        output or local variable of the FMU; ``pyharness list SCENARIO
        --signals`` lists them).
    stop_time : float, optional
        End time [s] instead of the scenario's.
    formats : sequence of {"csv", "parquet"}
        Table files written beside the JSON (checked before the run starts).
    max_seconds : float or None
        Refuse a run whose estimated wall time (:func:`estimate_run`: output
        samples times the cost per sample, measured by an earlier result of the
        same name in ``out_dir`` when there is one) is longer; None: no limit.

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
    FMUFileError
        The file is not an FMU, or not the model its name promises.
    """
    import fmpy

    if write:
        formats = check_formats(formats)
    sdir = Path(scenario_dir or _sc.DEFAULT_SCENARIO_DIR)
    fdir = Path(fmu_dir or _sc.DEFAULT_FMU_DIR)
    sets = parameter_sets if parameter_sets is not None else _sc.load_parameter_sets(sdir)
    if not isinstance(scenario, Scenario):
        scenario = _sc.load_scenario(scenario, sdir, parameter_sets=sets,
                                     known_fmus=_sc.known_fmu_stems(fdir) or None)
    if signals is not None or stop_time is not None:
        scenario = _with_changes(scenario, signals, stop_time)
    info = fmu_info if fmu_info is not None else read_fmu(fdir / f"{scenario.fmu}.fmu")
    check_model(info, scenario.fmu)
    if instance is not None:
        fmu_instance, unzipdir, fmu_log = instance.fmu, instance.unzipdir, instance.log
    if fmu_instance is not None and unzipdir is None:
        raise TypeError("run_scenario: fmu_instance needs the unzipdir it was extracted to")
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
    previous = Path(out_dir or _sc.REPO_ROOT / "results") / f"{name or scenario.name}.json"
    _check_size(scenario, interval, len(outputs_of(scenario, info)), max_values, max_seconds,
                previous if previous.is_file() else None)
    start_values = {k: coerce_value(info.variables[k], v) for k, v in values.items()}
    outputs = outputs_of(scenario, info)
    calculated = [n for n, v in info.variables.items()
                  if v.causality == "calculatedParameter" and v.type == "Real"]

    if fmu_log is not None:
        log = fmu_log
        log.messages.clear()
    else:
        log = LogCollector()
    t0 = _time.perf_counter()
    own = None
    if fmu_instance is None:
        # an instance of this run: its messages reach its own log through the process's
        # one logger (a logger= callback of fmpy's would leave fmpy's proxy pointing at
        # freed memory once the run is over, see pyharness.fmu.restore_log_proxy)
        own = FMUInstance(info, scenario.fmi_type)
        fmu_instance, unzipdir, log = own.fmu, own.unzipdir, own.log
    try:
        # the model's states, read during the run, judge a failure (see _failure)
        states = StateSampler(md, scenario.start_time, scenario.stop_time)
        if cs_loop.supports(md, scenario.fmi_type, scenario.inputs):
            res = _run_own_loop(scenario, info, fmu_instance, log, rtol, interval,
                                start_values, outputs, states)
        else:
            res = _run_fmpy(fmpy, scenario, fmu_instance, unzipdir, log, rtol, interval,
                            start_values, outputs, md, states)
        wall = _time.perf_counter() - t0
        if len(res) == 0 or \
                res["time"][-1] < scenario.stop_time - 1e-9 * max(1.0, scenario.stop_time):
            last = float(res["time"][-1]) if len(res) else scenario.start_time
            raise _failure(scenario, last, "the simulation stopped early", log, res, states)
    finally:
        if own is not None:
            own.close()

    t = np.array(res["time"], dtype=float)
    signals = {s: np.array(res[s], dtype=float) for s in scenario.signals}
    all_params = {}
    for v in info.variables.values():
        if v.causality == "parameter":
            all_params[v.name] = start_values.get(v.name, default_value(v))
    calc_values = {c: float(res[c][0]) for c in calculated}

    meta = {
        "scenario": scenario.name,
        "name": name or scenario.name,
        "description": scenario.description,
        "scenario_file": str(scenario.path) if scenario.path else None,
        "fmu": fmu_metadata(info),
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
        "units": {s: variable_unit(info.variables[s]) for s in scenario.signals},
        "n_samples": int(len(t)),
        "versions": versions(),
        "wall_time_s": wall,
        "timestamp_utc": timestamp(),
        "fmu_log": log.messages[-50:],
        "metrics": None,
    }
    result = Result(name or scenario.name, t, signals, meta)
    if scenario.metrics.get("trajectory") == "pick_and_place":
        from .metrics import tracking_metrics
        band = scenario.metrics.get("band")
        meta["metrics"] = tracking_metrics(t, signals, all_params, band=band).as_dict()
    if write:
        write_results(result, out_dir or _sc.REPO_ROOT / "results", formats)
    return result


def _run_own_loop(scenario, info, fmu_instance, log, rtol, interval, start_values, outputs,
                  states):
    """The harness's own Co-Simulation loop (:mod:`pyharness.cs_loop`): the values
    fmpy.simulate_fmu records, at a fraction of its cost per output point."""
    from fmpy.util import auto_interval
    reached = [scenario.start_time]
    try:
        return cs_loop.simulate_cs(
            fmu_instance, info.model_description, start_time=scenario.start_time,
            stop_time=scenario.stop_time, relative_tolerance=rtol,
            output_interval=interval if interval is not None
            else auto_interval(scenario.stop_time - scenario.start_time),
            start_values=start_values, output=outputs, progress=reached, states=states)
    except Exception as exc:  # fmpy's FMICallException, or a failure of its setters
        states.read(fmu_instance, reached[0])   # the states at the failure
        raise _failure(scenario, reached[0], f"{type(exc).__name__}: {exc}", log,
                       getattr(exc, "recorded", None), states) from exc


def _run_fmpy(fmpy, scenario, fmu_instance, unzipdir, log, rtol, interval, start_values,
              outputs, md, states):
    """fmpy.simulate_fmu: Model Exchange runs and runs with inputs."""
    reached = [scenario.start_time]
    recorders = []

    def step_finished(t, recorder):
        reached[0] = t
        if not recorders:
            recorders.append(recorder)
        if states.due(t):
            states.read(recorder.fmu, t)
        return True

    try:
        # with an instance, fmpy extracts nothing when given the unzipped folder
        return fmpy.simulate_fmu(
            str(unzipdir), validate=False,
            start_time=scenario.start_time,
            stop_time=scenario.stop_time, relative_tolerance=rtol,
            output_interval=interval, fmi_type=scenario.fmi_type,
            start_values=start_values, output=outputs,
            input=_input_array(scenario.inputs),
            step_finished=step_finished, model_description=md, fmu_instance=fmu_instance)
    except Exception as exc:  # fmpy raises plain Exception subclasses from the solver
        recorded = None
        if recorders:
            states.read(recorders[0].fmu, reached[0])   # the states at the failure
            try:
                recorded = recorders[0].result()
            except Exception:   # a recorder the failure left unreadable
                recorded = None
        raise _failure(scenario, reached[0], f"{type(exc).__name__}: {exc}", log,
                       recorded, states) from exc


def _failure(scenario, reached, cause, log, recorded, states=None):
    """The SimulationError of a failed run; what was recorded until the failure, and the
    model's states read from the instance during the run and at the failure
    (:class:`pyharness.fmu.StateSampler`), say whether the states were growing (the
    controller diverged) or the solver gave up."""
    from .metrics import failure_kind
    kind, detail = "unknown", "nothing recorded before the failure"
    if recorded is not None and len(recorded):
        try:
            kind, detail = failure_kind(recorded["time"], {n: recorded[n] for n in
                                                           recorded.dtype.names if n != "time"})
        except Exception as exc:  # noqa: BLE001 - the diagnosis must not hide the failure
            detail = f"the recorded samples could not be read ({exc})"
    if kind != "diverged" and states:
        t, x = states.history()
        s_kind, s_detail = failure_kind(t, {f"state {n}": v for n, v in x.items()},
                                        min_samples=3, what="state")
        if s_kind == "diverged" or (kind == "unknown" and s_kind == "solver"):
            kind, detail = s_kind, s_detail
        elif kind == "solver" and s_kind == "solver":
            detail += " (nor was any state)"
    return SimulationError(scenario.name, reached, scenario.stop_time, cause, log.messages,
                           kind, detail)
