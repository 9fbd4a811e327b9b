"""Co-simulation master: several Co-Simulation FMUs coupled with a fixed communication step.

The master steps FMI 2.0 Co-Simulation FMUs (fmpy's ``FMU2Slave``) from
``start_time`` to ``stop_time`` with one communication step ``h``; between
steps it copies each connected output to the input it feeds, and the input
is held constant over the next step (zero-order hold). Three methods are offered:

``"gauss-seidel"`` (default)
    The FMUs step one after the other in ``order``; an FMU sees the outputs
    at ``t + h`` of the FMUs that stepped before it in the same step, and the
    outputs at ``t`` of the others.
``"jacobi"``
    Every FMU sees the outputs at ``t``; the steps are independent.
``"iterative"``
    Each communication step is repeated until the coupled values agree: the FMUs' states
    are saved at ``t`` (``fmi2GetFMUstate``), every FMU steps with its inputs held at a
    guess ``u``, the outputs ``y(t + h)`` that feed them are read, and while
    ``|y - u| > iteration_tolerance * (1 + |u|)`` the states are restored and the step is
    repeated with the next guess (Newton's method with a finite-difference Jacobian of
    the coupling, kept across steps). The accepted step holds each input at the value its
    source has at the end of the step, so an algebraic loop across FMUs (an output that
    depends directly on an input fed by the other FMU's directly dependent output) is
    solved at every communication point instead of delayed by a step; the start time is
    solved the same way without stepping. Needs FMUs that can save and restore their
    state (``canGetAndSetFMUstate``). The tolerance must stay above the noise of the FMUs'
    own solutions: a repeated step with inputs changed by 1e-8 may take another number of
    internal solver steps (measured on ``cosim/arm_ctc_measured.toml``: 1e-10 is reached
    at the FMUs' tolerance 1e-6, where a 1 ms step is one internal step, not at 1e-8).

All three are first-order accurate in ``h`` (the held input differs from the
exact one by O(h)), so halving the step roughly halves the coupling error.
The first two do not iterate a step: an algebraic loop across FMUs is evaluated
with a one-step delay and can make the coupling unstable; use ``"iterative"``
or keep such loops inside one FMU.

Initialization: every FMU is instantiated, its parameters are set, and
``init_iterations`` sweeps of output -> input copies are made in
initialization mode and again after ``exitInitializationMode`` (stopping
early once nothing changes), so the outputs recorded at ``start_time``
(for example a controller's voltage computed from the plant's initial
angles) are consistent with the connected inputs.

Configuration file (TOML, ``cosim/NAME.toml``)
----------------------------------------------
Top level: ``description`` (str), ``start_time`` (s, default 0),
``stop_time`` (s, required), ``step`` (s, required, communication step),
``method`` (``"gauss-seidel"``, ``"jacobi"`` or ``"iterative"``), ``order`` (list of FMU
names, default the order of ``[fmus.*]``), ``init_iterations`` (int >= 1,
default 3), ``relative_tolerance`` (passed to every FMU's
``fmi2SetupExperiment``), ``output_interval`` (s, a multiple of ``step``;
default every step), ``max_iterations`` (int >= 1, default 50) and
``iteration_tolerance`` (default 1e-10) of the ``"iterative"`` method,
``connections`` (list of ``["fmu.output", "fmu.input"]`` pairs), ``signals`` (list of ``"fmu.variable"``, or a table
``column = "fmu.variable"``).

``[fmus.NAME]``: ``fmu`` (file stem in ``fmus/``, or a path ending in
``.fmu``, relative to the configuration file), ``parameter_sets`` (names of
``scenarios/parameter_sets.toml``, applied in order), ``parameters`` (table
name -> value, applied last; an unconnected input may be given a constant
value here).

Parameters are checked with :func:`pyharness.fmu.check_run` (unknown
names with close matches, unsettable variables, out-of-range physical
quantities) before any FMU is instantiated.
"""

from __future__ import annotations

import ctypes
import math
import time as _time
from dataclasses import dataclass
from pathlib import Path
from typing import Mapping

import numpy as np

from . import scenarios as _sc
from .fmu import (FMUInfo, FMUInstance, LogCollector, check_run, default_value,
                  fmi_call_exception, read_fmu, variable_unit)
from .results import MAX_RESULT_VALUES, Result, check_formats, timestamp, versions, write_results
from .errors import (CosimConfigError, CosimIterationError, CosimStepError,  # noqa: F401
                     MissingFileError, NotCoSimulationError, SimulationError)
from .cosim_config import (DEFAULT_COSIM_DIR, METHODS, CosimConfig, FMUSpec,  # noqa: F401
                           _check_connections, _num, _parameter_values, _resolve_ref, _split,
                           config_from_data, load_config)

__all__ = [
    "CosimConfigError",
    "NotCoSimulationError",
    "CosimStepError",
    "FMUSpec",
    "CosimConfig",
    "METHODS",
    "DEFAULT_COSIM_DIR",
    "load_config",
    "config_from_data",
    "RunPlan",
    "plan_run",
    "run_metadata",
    "run_cosim",
    "cosimulate",
]



# ------------------------------------------------------------------ slaves

class _Slave:
    """One instantiated FMU and the value references the master uses."""

    def __init__(self, name, info: FMUInfo):
        self.name = name
        self.info = info
        self.log = LogCollector()  # replaced by the instance's own once open
        self.instance = None   # pyharness.fmu.FMUInstance
        self.fmu = None        # its fmpy FMU2Slave
        self.out_vrs = []      # outputs that feed connections
        self.in_vrs = []       # inputs fed by connections
        self.in_src = []       # (slave, index in its out_vrs) per input
        self.rec_vrs = []      # recorded variables
        self.out_values = []   # last values read of out_vrs

    def open(self, tolerance, start_time, stop_time):
        self.instance = FMUInstance(self.info, "CoSimulation", instance_name=self.name)
        self.log = self.instance.log
        self.fmu = self.instance.fmu
        self.fmu.setupExperiment(tolerance=tolerance, startTime=start_time,
                                 stopTime=stop_time)

    def set_values(self, values):
        self.instance.set_values(values)

    def read_outputs(self):
        if self.out_vrs:
            self.out_values = self.fmu.getReal(self.out_vrs)
        return self.out_values

    def write_inputs(self):
        """Copy the current source values to this FMU's inputs; max change."""
        if not self.in_vrs:
            return 0.0
        vals = [s.out_values[i] for s, i in self.in_src]
        prev = getattr(self, "_last_in", None)
        self.fmu.setReal(self.in_vrs, vals)
        self._last_in = vals
        if prev is None:
            return math.inf
        return max(abs(a - b) / (1.0 + abs(b)) for a, b in zip(vals, prev))

    def close(self):
        if self.instance is not None:
            self.instance.terminate_quietly()
            self.instance.close()
            self.instance = None
            self.fmu = None


# ------------------------------------------------------------------ master

@dataclass
class RunPlan:
    """A checked co-simulation run: what every engine needs before instantiating an FMU.

    Attributes
    ----------
    step, stop_time : float
        Communication step and end time [s] (the configuration's or the overrides).
    method : str
    record_every : int
        Record every this many steps (``output_interval / step``).
    n_steps : int
        Whole steps of ``step``; ``n_total`` adds a last shorter one to reach ``stop_time``.
    n_total : int
    infos : dict of str to FMUInfo
    resolved : list of (str, variable, str, variable)
        The connections: source FMU and variable, destination FMU and variable.
    values : dict of str to dict
        FMU name -> parameter values to set.
    origin : dict of str to dict
        FMU name -> parameter -> where its value comes from.
    signals : list of (str, str, variable)
        Result column, FMU name, variable.
    """

    step: float
    stop_time: float
    method: str
    record_every: int
    n_steps: int
    n_total: int
    infos: dict
    resolved: list
    values: dict
    origin: dict
    signals: list


def _newton_matrix(g_of, u, g, before_each=None):
    """``dg/du - I`` of the fixed point ``u = g(u)`` by forward differences (one evaluation of
    ``g`` per element of ``u``, ``before_each`` called before each: e.g. restoring the FMU
    states the evaluation steps from); ``g = g(u)`` is given."""
    cols = []
    for j in range(len(u)):
        if before_each is not None:
            before_each()
        du = 1e-6 * (1.0 + abs(u[j]))
        up = u.copy()
        up[j] += du
        cols.append((g_of(up) - g) / du)
    return np.column_stack(cols) - np.eye(len(u))


def plan_run(cfg, *, step=None, method=None, stop_time=None, scenario_dir=None,
             overrides=None):
    """Check a configuration and its overrides against its FMUs.

    Parameters
    ----------
    cfg : CosimConfig
    step, method, stop_time, scenario_dir, overrides
        As in :func:`run_cosim`.

    Returns
    -------
    RunPlan

    Raises
    ------
    CosimConfigError, NotCoSimulationError, MissingFileError
        As :func:`run_cosim`, before any FMU is instantiated.
    """
    h = float(step if step is not None else cfg.step)
    t_stop = float(stop_time if stop_time is not None else cfg.stop_time)
    meth = method or cfg.method
    problems = []
    if not (_num(h) and h > 0):
        problems.append(f"step {h!r} s must be a positive number"
                        + (" (--step)" if step is not None else ""))
    if meth not in METHODS:
        problems.append(f"method {meth!r}: expected one of {', '.join(METHODS)}")
    if t_stop <= cfg.start_time:
        problems.append(f"stop_time {t_stop:g} s must be after start_time {cfg.start_time:g} s")
    record_every = 1
    if cfg.output_interval is not None and not problems:
        m = cfg.output_interval / h
        if abs(m - round(m)) > 1e-9 * max(1.0, m) or round(m) < 1:
            problems.append(f"output_interval {cfg.output_interval:g} s is not a multiple of "
                            f"the step {h:g} s")
        else:
            record_every = int(round(m))
    if problems:
        raise CosimConfigError(problems, source=str(cfg.path) if cfg.path else cfg.name)

    # --- read every FMU and check everything before instantiating any
    infos = {}
    for name, spec in cfg.fmus.items():
        info = read_fmu(spec.path)
        md = info.model_description
        if md.fmiVersion != "2.0":
            raise NotCoSimulationError(f"FMU '{name}' ({spec.path.name}) is FMI "
                                       f"{md.fmiVersion}; the master drives FMI 2.0",
                                       source=cfg.name)
        if md.coSimulation is None:
            raise NotCoSimulationError(f"FMU '{name}' ({spec.path.name}) has no "
                                       f"Co-Simulation interface (Model Exchange only); "
                                       f"export it with CS", source=cfg.name)
        if meth == "iterative" and not md.coSimulation.canGetAndSetFMUstate:
            raise NotCoSimulationError(f"FMU '{name}' ({spec.path.name}) cannot save and "
                                       f"restore its state (canGetAndSetFMUstate); the "
                                       f"iterative method repeats steps from a saved state",
                                       source=cfg.name)
        infos[name] = info
    cproblems, resolved, fed = _check_connections(cfg, infos)
    problems += cproblems

    sets = _sc.load_parameter_sets(scenario_dir) if any(
        s.parameter_sets for s in cfg.fmus.values()) else {}
    values, origin, pproblems = _parameter_values(cfg, sets)
    problems += pproblems
    for ref, v in (overrides or {}).items():
        fmu, var = _split(ref)
        if var is None or fmu not in values:
            problems.append(f"override '{ref}': expected 'fmu.parameter' with fmu one of "
                            f"{', '.join(values)}")
            continue
        values[fmu][var], origin[fmu][var] = v, "override"

    sig_targets = []
    for col, ref in cfg.signals.items():
        r = _resolve_ref(ref, infos, problems, "signal")
        if r is not None:
            sig_targets.append((col, r[0], r[1]))
    for name, info in infos.items():
        for p in check_run(info, values[name], []):
            problems.append(f"FMU '{name}': {p}")
        for k in values[name]:
            if f"{name}.{k}" in fed:
                problems.append(f"FMU '{name}': input '{k}' is both connected (from "
                                f"'{fed[name + '.' + k]}') and set as a parameter")
    if problems:
        raise CosimConfigError(problems, source=cfg.name)

    n_steps = int(math.floor((t_stop - cfg.start_time) / h + 1e-9))
    # a last, shorter step reaches stop_time when it is not a multiple of the step
    last_short = (t_stop - (cfg.start_time + n_steps * h)) > 1e-9 * max(1.0, t_stop)
    n_total = n_steps + (1 if last_short else 0)
    n_rec = n_total // record_every + 1 + (1 if n_total % record_every else 0)
    if n_rec * (len(sig_targets) + 1) > MAX_RESULT_VALUES:
        raise CosimConfigError([f"the run would record {n_rec:.3g} samples of "
                                f"{len(sig_targets) + 1} columns, more than the "
                                f"{MAX_RESULT_VALUES:.3g} values allowed: raise the step or "
                                f"output_interval"],
                               source=str(cfg.path) if cfg.path else cfg.name)
    return RunPlan(h, t_stop, meth, record_every, n_steps, n_total, infos, resolved, values,
                   origin, sig_targets)


def run_metadata(cfg, plan, master, *, n_samples, wall, logs, name=None):
    """The ``metadata`` of a co-simulation result (every engine writes the same keys).

    Parameters
    ----------
    cfg : CosimConfig
    plan : RunPlan
    master : dict
        Engine-specific settings, merged into ``metadata["master"]``.
    n_samples : int
    wall : float
        Wall time of the run [s].
    logs : dict of str to list
        FMU name -> last log messages.
    name : str, optional
        The result's name (default the configuration's).
    """
    all_params = {}
    for fname, info in plan.infos.items():
        for v in info.variables.values():
            if v.causality == "parameter":
                all_params[f"{fname}.{v.name}"] = plan.values[fname].get(v.name,
                                                                         default_value(v))
    return {
        "scenario": cfg.name,
        "name": name or cfg.name,
        "kind": "co-simulation",
        "description": cfg.description,
        "config_file": str(cfg.path) if cfg.path else None,
        "fmus": {fname: {"file": info.path.name, "sha256": info.sha256,
                         "exporter": info.generation_tool,
                         "model_name": info.model_description.modelName,
                         "guid": info.model_description.guid,
                         "fmi_version": info.model_description.fmiVersion}
                 for fname, info in plan.infos.items()},
        "master": {"step": plan.step, "start_time": cfg.start_time,
                   "stop_time": plan.stop_time, "n_steps": plan.n_total,
                   "record_every": plan.record_every,
                   "relative_tolerance": cfg.relative_tolerance, **master},
        "connections": [list(c) for c in cfg.connections],
        "parameters": all_params,
        "parameter_origin": {f"{n}.{k}": o for n, org in plan.origin.items()
                             for k, o in org.items()},
        "signals": {col: ref for col, ref in cfg.signals.items()},
        "units": {col: variable_unit(var) for col, _, var in plan.signals},
        "n_samples": int(n_samples),
        "versions": versions(),
        "wall_time_s": wall,
        "timestamp_utc": timestamp(),
        "fmu_log": logs,
        "metrics": None,
    }


def run_cosim(config, *, step=None, method=None, stop_time=None, out_dir=None, write=False,
              fmu_dir=None, cosim_dir=None, scenario_dir=None, overrides=None, name=None,
              formats=("csv",)):
    """Run a co-simulation with a fixed communication step.

    Parameters
    ----------
    config : CosimConfig or str or path-like
        A configuration, or a file (path or stem in ``cosim/``).
    step : float, optional
        Communication step [s]; overrides the configuration's.
    method : {"gauss-seidel", "jacobi", "iterative"}, optional
        Overrides the configuration's.
    stop_time : float, optional
        [s]; overrides the configuration's.
    out_dir : path-like, optional
        Where ``NAME.csv`` and ``NAME.json`` go when ``write``; default ``results/``.
    write : bool
        Write the result through :func:`pyharness.results.write_results`.
    formats : sequence of {"csv", "parquet"}
        Table formats written when ``write`` (as :func:`pyharness.results.write_results`).
    fmu_dir, cosim_dir : path-like, optional
        Folders of the FMUs and of the configuration files.
    scenario_dir : path-like, optional
        Folder holding ``parameter_sets.toml``; default ``scenarios/``.
    overrides : mapping, optional
        ``"fmu.parameter"`` -> value, applied after the configuration's values.
    name : str, optional
        Name of the result (file stem of its CSV and JSON); default the
        configuration's name.

    Returns
    -------
    Result
        ``time`` = the recorded communication points; one signal per
        configured column; ``metadata`` describes the FMUs, parameters,
        connections and master settings.

    Raises
    ------
    CosimConfigError
        Bad configuration, unknown or misdirected connection, unknown
        signal or parameter, out-of-range value (before any FMU steps).
    NotCoSimulationError
        An FMU without a Co-Simulation interface (or, for ``"iterative"``, without
        state save and restore).
    CosimStepError
        An FMU call failed during initialization or a step, or the iterative method's
        coupled values did not agree (FMU, time, log).
    MissingFileError
        An FMU file is missing.
    """
    if not isinstance(config, CosimConfig):
        config = load_config(config, cosim_dir=cosim_dir, fmu_dir=fmu_dir)
    cfg = config
    result_name = name or cfg.name
    if write:  # an unknown format is refused before the run, not after it
        formats = check_formats(formats)
    plan = plan_run(cfg, step=step, method=method, stop_time=stop_time,
                    scenario_dir=scenario_dir, overrides=overrides)
    h, t_stop, meth, record_every = plan.step, plan.stop_time, plan.method, plan.record_every
    infos, resolved, values = plan.infos, plan.resolved, plan.values
    n_steps, n_total = plan.n_steps, plan.n_total

    # --- wiring
    slaves = {n: _Slave(n, infos[n]) for n in cfg.fmus}
    src_index = {}
    for sname, svar, dname, dvar in resolved:
        s = slaves[sname]
        key = (sname, svar.valueReference)
        if key not in src_index:
            src_index[key] = len(s.out_vrs)
            s.out_vrs.append(svar.valueReference)
        d = slaves[dname]
        d.in_vrs.append(dvar.valueReference)
        d.in_src.append((s, src_index[key]))
    rec = []  # (column, slave, index into its rec_vrs)
    for col, fname, var in plan.signals:
        sl = slaves[fname]
        rec.append((col, sl, len(sl.rec_vrs)))
        sl.rec_vrs.append(var.valueReference)
    order = [slaves[n] for n in cfg.order]

    n_rec = n_total // record_every + 1 + (1 if n_total % record_every else 0)
    t_rec = np.empty(n_rec)
    data = np.empty((n_rec, len(rec)))
    k_rec = 0

    def record(t):
        nonlocal k_rec
        vals = {sl.name: (sl.fmu.getReal(sl.rec_vrs) if sl.rec_vrs else [])
                for sl in order}
        t_rec[k_rec] = t
        for j, (col, sl, i) in enumerate(rec):
            data[k_rec, j] = vals[sl.name][i]
        k_rec += 1

    current = [None, cfg.start_time]  # (FMU being called, time) for error reports

    def fail(exc):
        sl = current[0]
        fname = sl.name if sl else "?"
        log = sl.log.messages if sl else []
        return CosimStepError(cfg.name, fname, current[1], t_stop,
                              f"{type(exc).__name__}: {exc}", log)

    def sweep():
        change = 0.0
        for sl in order:
            current[0] = sl
            change = max(change, sl.write_inputs())
            sl.read_outputs()
        return change

    # "iterative": the connections as one vector u (destination slave, index in its
    # inputs, source slave, index in its outputs)
    links = [(d, j, src, i) for d in order for j, (src, i) in enumerate(d.in_src)]
    in_index = {sl.name: [n for n, (d, _j, _s, _i) in enumerate(links) if d is sl]
                for sl in order}
    iterations = []
    saved = {}
    newton = {"A": None, "jacobians": 0}

    def set_coupled(u):
        for sl in order:
            if sl.in_vrs:
                current[0] = sl
                sl.fmu.setReal(sl.in_vrs, [float(u[n]) for n in in_index[sl.name]])

    def read_coupled():
        for sl in order:
            current[0] = sl
            sl.read_outputs()
        return np.array([src.out_values[i] for _d, _j, src, i in links])

    def agree(u, r):
        return bool(np.all(np.abs(r) <= cfg.iteration_tolerance * (1.0 + np.abs(u))))

    def hold(u):
        for sl in order:   # the inputs now hold what the sources give
            sl._last_in = [float(u[n]) for n in in_index[sl.name]]

    def solve_at_start():
        """The coupled values at the start time: an algebraic loop across FMUs solved by
        Newton's method on the outputs read after setting the inputs (no step is taken);
        the number of evaluations."""
        def g_of(u):
            set_coupled(u)
            return read_coupled()
        u = np.array([src.out_values[i] for _d, _j, src, i in links])
        g = g_of(u)
        evals = 1
        for k in range(cfg.max_iterations + 1):
            r = g - u
            if agree(u, r):
                break
            if k == cfg.max_iterations:
                worst = float(np.max(np.abs(r) / (1.0 + np.abs(u))))
                raise CosimIterationError(f"the coupled values at the start time did not agree "
                                    f"after {k} Newton steps (largest relative difference "
                                    f"{worst:.3g} > iteration_tolerance "
                                    f"{cfg.iteration_tolerance:g})")
            evals += len(u)
            u = u - np.linalg.solve(_newton_matrix(g_of, u, g), r)
            g = g_of(u)
            evals += 1
        hold(u)
        return evals

    def step_iteratively(t, hk):
        """One communication step repeated until the held inputs u equal their sources'
        values g(u) at its end; the number of passes.

        Newton's method on g(u) - u = 0 with a Jacobian of g by finite differences (one
        pass per input), kept across steps and recomputed only when a pass does not
        shrink the difference tenfold: the coupling is nearly linear over a step, so a
        step usually takes two passes.
        """
        from fmpy.fmi2 import fmi2FMUstate
        for sl in order:
            current[0] = sl
            st = saved.setdefault(sl.name, fmi2FMUstate())
            sl.fmu.fmi2GetFMUstate(sl.fmu.component, ctypes.byref(st))

        def restore():
            for sl in order:
                current[0] = sl
                sl.fmu.fmi2SetFMUstate(sl.fmu.component, saved[sl.name])

        def g_of(u):
            set_coupled(u)
            for sl in order:
                current[0] = sl
                sl.fmu.doStep(t, hk)
            return read_coupled()

        u = np.array([src.out_values[i] for _d, _j, src, i in links])
        g = g_of(u)
        r = g - u
        passes, updates = 1, 0
        while not agree(u, r):
            if updates >= cfg.max_iterations:
                worst = float(np.max(np.abs(r) / (1.0 + np.abs(u))))
                raise CosimIterationError(
                    f"the coupled values did not agree after {updates} new guesses "
                    f"({passes} passes of the step) (largest relative difference "
                    f"{worst:.3g} > iteration_tolerance {cfg.iteration_tolerance:g}); the "
                    f"FMUs' results may not be smooth in their inputs at this level (their "
                    f"solvers' internal steps): raise iteration_tolerance or max_iterations")
            if newton["A"] is None:
                newton["A"] = _newton_matrix(g_of, u, g, before_each=restore)
                passes += len(u)
                newton["jacobians"] += 1
            restore()
            try:
                u_new = u - np.linalg.solve(newton["A"], r)
            except np.linalg.LinAlgError:
                u_new = g                      # singular: one fixed-point pass
            g = g_of(u_new)
            passes += 1
            updates += 1
            r_new = g - u_new
            if np.max(np.abs(r_new)) > 0.1 * np.max(np.abs(r)):
                newton["A"] = None             # slow: a fresh Jacobian next time
            u, r = u_new, r_new
        hold(u)
        return passes

    t0 = _time.perf_counter()
    init_sweeps = 0
    try:
        for sl in order:
            current[0] = sl
            sl.open(cfg.relative_tolerance, cfg.start_time, t_stop)
            sl.set_values(values[sl.name])
        for sl in order:
            current[0] = sl
            sl.fmu.enterInitializationMode()
        for sl in order:
            current[0] = sl
            sl.read_outputs()
        for _ in range(cfg.init_iterations):
            sweep()
            init_sweeps += 1
        for sl in order:
            current[0] = sl
            sl.fmu.exitInitializationMode()
        for sl in order:
            current[0] = sl
            sl.read_outputs()
        # inputs set in initialization mode are kept, but outputs computed from the
        # initial states are only final after exitInitializationMode: sweep again
        for _ in range(cfg.init_iterations):
            init_sweeps += 1
            if sweep() <= 1e-12:
                break
        if meth == "iterative":
            init_sweeps += solve_at_start()
        record(cfg.start_time)

        t = cfg.start_time
        for k in range(n_total):
            hk = h if k < n_steps else t_stop - t
            current[1] = t
            if meth == "iterative":
                iterations.append(step_iteratively(t, hk))
            elif meth == "jacobi":
                for sl in order:
                    current[0] = sl
                    sl.write_inputs()
                for sl in order:
                    current[0] = sl
                    sl.fmu.doStep(t, hk)
                for sl in order:
                    current[0] = sl
                    sl.read_outputs()
            else:
                for sl in order:
                    current[0] = sl
                    sl.write_inputs()
                    sl.fmu.doStep(t, hk)
                    sl.read_outputs()
            t = cfg.start_time + (k + 1) * h if k < n_steps else t_stop
            if (k + 1) % record_every == 0 or k + 1 == n_total:
                # propagate first, so that an output with direct feedthrough is recorded
                # with the inputs it will hold over the next step (as ecos records it)
                for sl in order:
                    current[0] = sl
                    sl.write_inputs()
                current[0] = None
                record(t)
    except (fmi_call_exception(), CosimIterationError) as exc:
        err = fail(exc)
        for sl in slaves.values():
            sl.close()
        raise err from exc
    finally:
        for sl in order:
            if sl.name in saved and sl.fmu is not None:
                try:
                    sl.fmu.fmi2FreeFMUstate(sl.fmu.component, ctypes.byref(saved[sl.name]))
                except fmi_call_exception():  # refused after a failed step; close anyway
                    pass
        saved.clear()
    wall = _time.perf_counter() - t0
    logs = {sl.name: sl.log.messages[-50:] for sl in slaves.values()}
    for sl in slaves.values():
        sl.close()

    t_arr = t_rec[:k_rec].copy()
    signals = {col: data[:k_rec, j].copy() for j, (col, _, _) in enumerate(rec)}
    master = {"engine": "builtin", "method": meth, "order": list(cfg.order),
              "init_sweeps": init_sweeps,
              "hold": "zero-order hold of every input over a step"}
    if meth == "iterative":
        master.update(hold="each input held at its source's value at the end of the step",
                      max_iterations=cfg.max_iterations,
                      iteration_tolerance=cfg.iteration_tolerance,
                      passes_mean=float(np.mean(iterations)) if iterations else 0.0,
                      passes_max=int(max(iterations)) if iterations else 0,
                      jacobians=newton["jacobians"])
    meta = run_metadata(cfg, plan, master, n_samples=len(t_arr), wall=wall, logs=logs,
                        name=result_name)
    result = Result(result_name, t_arr, signals, meta)
    if write:
        write_results(result, out_dir or _sc.REPO_ROOT / "results", formats)
    return result


def cosimulate(fmus, connections, *, step, stop_time, signals=(), parameters=None,
               method="gauss-seidel", order=None, start_time=0.0, init_iterations=3,
               relative_tolerance=None, output_interval=None, name="cosim", **kwargs):
    """Build a configuration from Python values and run it.

    Parameters
    ----------
    fmus : mapping of str to path-like
        FMU name -> ``.fmu`` file.
    connections : sequence of (str, str)
        ``("fmu.output", "fmu.input")`` pairs.
    step, stop_time : float
        Communication step and end time [s].
    signals : sequence of str or mapping, optional
        ``"fmu.variable"`` to record (or column -> ``"fmu.variable"``).
    parameters : mapping of str to mapping, optional
        FMU name -> {parameter: value}.
    method, order, start_time, init_iterations, relative_tolerance, output_interval
        As in the configuration file.
    name : str
        Result name.
    **kwargs
        Passed to :func:`run_cosim` (``out_dir``, ``write``, ...).

    Returns
    -------
    Result
    """
    data = {"name": name, "step": step, "stop_time": stop_time, "start_time": start_time,
            "method": method, "init_iterations": init_iterations,
            "fmus": {n: {"fmu": str(Path(p).resolve()),
                         "parameters": dict((parameters or {}).get(n, {}))}
                     for n, p in fmus.items()},
            "connections": [list(c) for c in connections],
            "signals": dict(signals) if isinstance(signals, Mapping) else list(signals)}
    if order is not None:
        data["order"] = list(order)
    if relative_tolerance is not None:
        data["relative_tolerance"] = relative_tolerance
    if output_interval is not None:
        data["output_interval"] = output_interval
    unknown = set((parameters or {})) - set(fmus)
    if unknown:
        raise CosimConfigError(f"parameters for unknown FMU(s) {', '.join(sorted(unknown))}",
                               source=name)
    return run_cosim(config_from_data(data, name=name), **kwargs)
