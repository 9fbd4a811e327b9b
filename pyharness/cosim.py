"""Co-simulation master: several Co-Simulation FMUs coupled with a fixed communication step.

The master steps FMI 2.0 Co-Simulation FMUs (fmpy's ``FMU2Slave``) from
``start_time`` to ``stop_time`` with one communication step ``h``; between
steps it copies each connected output to the input it feeds, and the input
is held constant over the next step (zero-order hold). Two orders are offered:

``"gauss-seidel"`` (default)
    The FMUs step one after the other in ``order``; an FMU sees the outputs
    at ``t + h`` of the FMUs that stepped before it in the same step, and the
    outputs at ``t`` of the others.
``"jacobi"``
    Every FMU sees the outputs at ``t``; the steps are independent.

Both are first-order accurate in ``h`` (the held input differs from the
exact one by O(h)), so halving the step roughly halves the coupling error.
Neither iterates a step: an algebraic loop across FMUs (an output that
depends directly on an input fed by the other FMU's directly dependent
output) is evaluated with a one-step delay and can make the coupling
unstable; keep such loops inside one FMU.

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
``method`` (``"gauss-seidel"`` or ``"jacobi"``), ``order`` (list of FMU
names, default the order of ``[fmus.*]``), ``init_iterations`` (int >= 1,
default 3), ``relative_tolerance`` (passed to every FMU's
``fmi2SetupExperiment``), ``output_interval`` (s, a multiple of ``step``;
default every step), ``connections`` (list of ``["fmu.output",
"fmu.input"]`` pairs), ``signals`` (list of ``"fmu.variable"``, or a table
``column = "fmu.variable"``).

``[fmus.NAME]``: ``fmu`` (file stem in ``fmus/``, or a path ending in
``.fmu``, relative to the configuration file), ``parameter_sets`` (names of
``scenarios/parameter_sets.toml``, applied in order), ``parameters`` (table
name -> value, applied last; an unconnected input may be given a constant
value here).

Parameters are checked with :func:`pyharness.runner.check_run` (unknown
names with close matches, unsettable variables, out-of-range physical
quantities) before any FMU is instantiated.
"""

from __future__ import annotations

import math
import time as _time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Mapping

import numpy as np

from . import scenarios as _sc
from .fmu import (FMUInfo, FMUInstance, LogCollector, LogRouter, check_run, default_value,
                  fmi_call_exception, read_fmu, variable_unit)
from .tomlfile import read_toml
from .results import MAX_RESULT_VALUES, Result, timestamp, versions, write_results
from .errors import (CosimConfigError, CosimStepError, MissingFileError,  # noqa: F401
                     NotCoSimulationError, SimulationError, close_matches)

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
    "run_cosim",
    "cosimulate",
]

METHODS = ("gauss-seidel", "jacobi")
"""Coupling orders the master offers."""

DEFAULT_COSIM_DIR = _sc.REPO_ROOT / "cosim"
"""Folder of the co-simulation configuration files."""


# ------------------------------------------------------------ configuration

@dataclass(frozen=True)
class FMUSpec:
    """One FMU of a co-simulation.

    Attributes
    ----------
    name : str
        Name used in connections and signals (no dots).
    path : Path
        The ``.fmu`` file.
    parameters : dict
        Name -> value, applied after the parameter sets.
    parameter_sets : tuple of str
        Names of ``scenarios/parameter_sets.toml`` applied in order.
    """

    name: str
    path: Path
    parameters: Mapping = field(default_factory=dict)
    parameter_sets: tuple = ()


@dataclass
class CosimConfig:
    """A validated co-simulation configuration (see the module docstring).

    Attributes
    ----------
    name : str
    fmus : dict of str to FMUSpec
        In declaration order.
    connections : list of (str, str)
        ``("fmu.output", "fmu.input")`` pairs.
    step : float
        Communication step [s].
    stop_time, start_time : float
        [s].
    signals : dict of str to str
        Result column -> ``"fmu.variable"``.
    method : str
        One of :data:`METHODS`.
    order : list of str
        Stepping order (Gauss-Seidel); every FMU once.
    init_iterations : int
    relative_tolerance : float or None
    output_interval : float or None
        [s]; ``None`` records every step.
    description : str
    path : Path or None
        The configuration file, if read from one.
    """

    name: str
    fmus: dict
    connections: list
    step: float
    stop_time: float
    start_time: float = 0.0
    signals: dict = field(default_factory=dict)
    method: str = "gauss-seidel"
    order: list = field(default_factory=list)
    init_iterations: int = 3
    relative_tolerance: float | None = None
    output_interval: float | None = None
    description: str = ""
    path: Path | None = None


_TOP_KEYS = {"name", "description", "start_time", "stop_time", "step", "method", "order",
             "init_iterations", "relative_tolerance", "output_interval", "fmus",
             "connections", "signals"}
_FMU_KEYS = {"fmu", "parameters", "parameter_sets"}


def _num(v):
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


def _close_text(name, candidates):
    m = close_matches(name, candidates)
    return f" (close matches: {m})" if m else " (no close match)"


def _check_keys(data, allowed, where, problems):
    for k in data:
        if k not in allowed:
            problems.append(f"{where}unknown key '{k}'{_close_text(k, sorted(allowed))}")


def config_from_data(data, *, name="cosim", base_dir=None, fmu_dir=None, path=None):
    """Validate a parsed configuration (a dict as read from TOML).

    Parameters
    ----------
    data : mapping
    name : str
        Result name when ``data`` has no ``name`` key.
    base_dir : path-like, optional
        Folder against which ``.fmu`` paths are resolved (the file's folder).
    fmu_dir : path-like, optional
        Folder of FMUs named by stem; default ``fmus/``.
    path : path-like, optional
        Recorded as the configuration's source.

    Returns
    -------
    CosimConfig

    Raises
    ------
    CosimConfigError
        With every schema problem found.
    """
    problems = []
    if not isinstance(data, Mapping):
        raise CosimConfigError("the configuration must be a table", source=str(path or name))
    _check_keys(data, _TOP_KEYS, "", problems)
    base = Path(base_dir) if base_dir else Path.cwd()
    fdir = Path(fmu_dir or _sc.DEFAULT_FMU_DIR)

    # the scenario files' number check, so both formats report problems alike
    for key, required, positive in (("stop_time", True, True), ("step", True, True),
                                    ("start_time", False, False),
                                    ("relative_tolerance", False, True),
                                    ("output_interval", False, True)):
        _sc._check_number(data, key, problems, required=required, positive=positive,
                          nonnegative=not positive)
    method = data.get("method", "gauss-seidel")
    if method not in METHODS:
        problems.append(f"key 'method' = {method!r}: expected one of {', '.join(METHODS)}")
    init_it = data.get("init_iterations", 3)
    if not isinstance(init_it, int) or isinstance(init_it, bool) or init_it < 1:
        problems.append(f"key 'init_iterations' = {init_it!r}: expected an integer >= 1")

    fmus = {}
    raw_fmus = data.get("fmus")
    if not isinstance(raw_fmus, Mapping) or not raw_fmus:
        problems.append("missing or empty table 'fmus' ([fmus.NAME] with fmu = ...)")
        raw_fmus = {}
    for fname, spec in raw_fmus.items():
        where = f"fmus.{fname}: "
        if "." in fname or not fname:
            problems.append(f"{where}an FMU name must be non-empty and have no '.'")
            continue
        if not isinstance(spec, Mapping):
            problems.append(f"{where}expected a table")
            continue
        _check_keys(spec, _FMU_KEYS, where, problems)
        ref = spec.get("fmu")
        if not isinstance(ref, str) or not ref:
            problems.append(f"{where}missing key 'fmu' (file stem in fmus/ or a .fmu path)")
            continue
        p = Path(ref)
        fpath = (p if p.is_absolute() else base / p) if ref.endswith(".fmu") \
            else fdir / f"{ref}.fmu"
        params = spec.get("parameters", {})
        if not isinstance(params, Mapping):
            problems.append(f"{where}'parameters' must be a table of name = value")
            params = {}
        sets = spec.get("parameter_sets", [])
        if not isinstance(sets, list) or not all(isinstance(s, str) for s in sets):
            problems.append(f"{where}'parameter_sets' must be a list of set names")
            sets = []
        fmus[fname] = FMUSpec(fname, fpath, dict(params), tuple(sets))

    connections = []
    raw_conn = data.get("connections", [])
    if not isinstance(raw_conn, list):
        problems.append("'connections' must be a list of [\"fmu.output\", \"fmu.input\"]")
        raw_conn = []
    for c in raw_conn:
        if (not isinstance(c, (list, tuple)) or len(c) != 2
                or not all(isinstance(x, str) for x in c)):
            problems.append(f"connection {c!r}: expected a pair [\"fmu.output\", \"fmu.input\"]")
            continue
        connections.append((c[0], c[1]))

    raw_sig = data.get("signals", [])
    if isinstance(raw_sig, list) and all(isinstance(s, str) for s in raw_sig):
        signals = {s: s for s in raw_sig}
    elif isinstance(raw_sig, Mapping) and all(isinstance(s, str) for s in raw_sig.values()):
        signals = dict(raw_sig)
    else:
        problems.append("'signals' must be a list of \"fmu.variable\" or a table "
                        "column = \"fmu.variable\"")
        signals = {}

    order = data.get("order", list(fmus))
    if not isinstance(order, list) or sorted(order) != sorted(fmus):
        problems.append(f"'order' = {order!r} must name every FMU ({', '.join(fmus)}) once")
        order = list(fmus)

    if problems:
        raise CosimConfigError(problems, source=str(path or name))
    cfg = CosimConfig(name=data.get("name", name), fmus=fmus, connections=connections,
                      step=float(data["step"]), stop_time=float(data["stop_time"]),
                      start_time=float(data.get("start_time", 0.0)), signals=signals,
                      method=method, order=list(order), init_iterations=init_it,
                      relative_tolerance=(float(data["relative_tolerance"])
                                          if "relative_tolerance" in data else None),
                      output_interval=(float(data["output_interval"])
                                       if "output_interval" in data else None),
                      description=data.get("description", ""),
                      path=Path(path) if path else None)
    _check_times(cfg)
    return cfg


def _check_times(cfg):
    problems = []
    if cfg.stop_time <= cfg.start_time:
        problems.append(f"stop_time {cfg.stop_time:g} s must be after start_time "
                        f"{cfg.start_time:g} s")
    if cfg.output_interval is not None:
        m = cfg.output_interval / cfg.step
        if abs(m - round(m)) > 1e-9 * max(1.0, m) or round(m) < 1:
            problems.append(f"output_interval {cfg.output_interval:g} s must be a multiple "
                            f"of the step {cfg.step:g} s")
    if problems:
        raise CosimConfigError(problems, source=cfg.name)


def load_config(path_or_name, *, cosim_dir=None, fmu_dir=None):
    """Read and validate a co-simulation configuration file.

    Parameters
    ----------
    path_or_name : path-like or str
        A ``.toml`` path, or a file stem in ``cosim_dir``.
    cosim_dir : path-like, optional
        Default ``cosim/`` of the repository.
    fmu_dir : path-like, optional
        Folder of the FMUs named by stem; default ``fmus/``.

    Returns
    -------
    CosimConfig

    Raises
    ------
    FileNotFoundError
        No such file.
    CosimConfigError
        The file is not valid TOML or does not match the schema.
    """
    p = Path(path_or_name)
    if not p.is_file():
        cand = Path(cosim_dir or DEFAULT_COSIM_DIR) / f"{path_or_name}.toml"
        if not cand.is_file():
            known = sorted(x.stem for x in Path(cosim_dir or DEFAULT_COSIM_DIR).glob("*.toml"))
            raise MissingFileError(f"co-simulation config '{path_or_name}' not found "
                                    f"(known: {', '.join(known) or 'none'})")
        p = cand
    data = read_toml(p, CosimConfigError)
    return config_from_data(data, name=p.stem, base_dir=p.parent, fmu_dir=fmu_dir, path=p)


# ------------------------------------------------------------------ checks

def _split(ref):
    fmu, sep, var = ref.partition(".")
    return (fmu, var) if sep and var else (fmu, None)


def _resolve_ref(ref, infos, problems, what):
    """(fmu, variable) of ``"fmu.var"``, or None after recording a problem."""
    fmu, var = _split(ref)
    if var is None:
        problems.append(f"{what} '{ref}': expected 'fmu.variable'")
        return None
    if fmu not in infos:
        problems.append(f"{what} '{ref}': unknown FMU '{fmu}'{_close_text(fmu, infos)}")
        return None
    if var not in infos[fmu].variables:
        problems.append(f"{what} '{ref}': FMU '{fmu}' has no variable '{var}'"
                        f"{_close_text(var, infos[fmu].variables)}")
        return None
    return fmu, infos[fmu].variables[var]


def _check_connections(cfg, infos):
    problems, resolved, fed = [], [], {}
    for src, dst in cfg.connections:
        a = _resolve_ref(src, infos, problems, "connection source")
        b = _resolve_ref(dst, infos, problems, "connection destination")
        if a is None or b is None:
            continue
        ca, cb = a[1].causality, b[1].causality
        pair = f"connection ('{src}', '{dst}')"
        if ca == "input" and cb == "input":
            problems.append(f"{pair} connects two inputs; the source must be an output")
            continue
        if ca == "output" and cb == "output":
            problems.append(f"{pair} connects two outputs; the destination must be an input")
            continue
        if ca != "output":
            problems.append(f"{pair}: source '{src}' is not an output (causality {ca})")
            continue
        if cb != "input":
            problems.append(f"{pair}: destination '{dst}' is not an input (causality {cb})")
            continue
        if a[0] == b[0]:
            problems.append(f"{pair} connects an FMU to itself; close the loop inside "
                            f"the model")
            continue
        if a[1].type != "Real" or b[1].type != "Real":
            problems.append(f"{pair}: only Real variables can be connected "
                            f"({a[1].type} -> {b[1].type})")
            continue
        if dst in fed:
            problems.append(f"input '{dst}' is fed twice (from '{fed[dst]}' and '{src}')")
            continue
        ua, ub = variable_unit(a[1]), variable_unit(b[1])
        if ua and ub and ua != ub:
            problems.append(f"{pair}: units differ ({ua} -> {ub})")
            continue
        fed[dst] = src
        resolved.append((a[0], a[1], b[0], b[1]))
    return problems, resolved, fed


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

    def open(self, tolerance, start_time, stop_time, router):
        self.instance = FMUInstance(self.info, "CoSimulation", instance_name=self.name,
                                    router=router)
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


def _parameter_values(cfg, sets):
    out, origin = {}, {}
    problems = []
    for name, spec in cfg.fmus.items():
        vals, org = {}, {}
        for sname in spec.parameter_sets:
            if sname not in sets:
                problems.append(f"fmus.{name}: unknown parameter set '{sname}'"
                                f"{_close_text(sname, sets)}")
                continue
            for k, v in sets[sname].values.items():
                vals[k], org[k] = v, f"set {sname}"
        for k, v in spec.parameters.items():
            vals[k], org[k] = v, "config"
        out[name], origin[name] = vals, org
    return out, origin, problems


# ------------------------------------------------------------------ master

def run_cosim(config, *, step=None, method=None, stop_time=None, out_dir=None, write=False,
              fmu_dir=None, cosim_dir=None, scenario_dir=None, overrides=None, name=None):
    """Run a co-simulation with a fixed communication step.

    Parameters
    ----------
    config : CosimConfig or str or path-like
        A configuration, or a file (path or stem in ``cosim/``).
    step : float, optional
        Communication step [s]; overrides the configuration's.
    method : {"gauss-seidel", "jacobi"}, optional
        Overrides the configuration's.
    stop_time : float, optional
        [s]; overrides the configuration's.
    out_dir : path-like, optional
        Where ``NAME.csv`` and ``NAME.json`` go when ``write``; default ``results/``.
    write : bool
        Write the result through :func:`pyharness.results.write_results`.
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
        An FMU without a Co-Simulation interface.
    CosimStepError
        An FMU call failed during initialization or a step (FMU, time, log).
    FMUNotFoundError
        An FMU file is missing.
    """
    if not isinstance(config, CosimConfig):
        config = load_config(config, cosim_dir=cosim_dir, fmu_dir=fmu_dir)
    cfg = config
    result_name = name or cfg.name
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

    signals_by_fmu = {n: [] for n in cfg.fmus}
    sig_targets = []
    for col, ref in cfg.signals.items():
        r = _resolve_ref(ref, infos, problems, "signal")
        if r is not None:
            signals_by_fmu[r[0]].append(r[1].name)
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
    for col, fname, var in sig_targets:
        sl = slaves[fname]
        rec.append((col, sl, len(sl.rec_vrs)))
        sl.rec_vrs.append(var.valueReference)
    order = [slaves[n] for n in cfg.order]

    n_steps = int(math.floor((t_stop - cfg.start_time) / h + 1e-9))
    # a last, shorter step reaches stop_time when it is not a multiple of the step
    last_short = (t_stop - (cfg.start_time + n_steps * h)) > 1e-9 * max(1.0, t_stop)
    n_total = n_steps + (1 if last_short else 0)
    n_rec = n_total // record_every + 1 + (1 if n_total % record_every else 0)
    if n_rec * (len(rec) + 1) > MAX_RESULT_VALUES:
        raise CosimConfigError([f"the run would record {n_rec:.3g} samples of {len(rec) + 1} "
                                f"columns, more than the {MAX_RESULT_VALUES:.3g} values "
                                f"allowed: raise the step or output_interval"],
                               source=str(cfg.path) if cfg.path else cfg.name)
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
        name = sl.name if sl else "?"
        log = sl.log.messages if sl else []
        return CosimStepError(cfg.name, name, current[1], t_stop,
                              f"{type(exc).__name__}: {exc}", log)

    def sweep():
        change = 0.0
        for sl in order:
            current[0] = sl
            change = max(change, sl.write_inputs())
            sl.read_outputs()
        return change

    router = LogRouter()
    t0 = _time.perf_counter()
    init_sweeps = 0
    try:
        for sl in order:
            current[0] = sl
            sl.open(cfg.relative_tolerance, cfg.start_time, t_stop, router)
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
        record(cfg.start_time)

        t = cfg.start_time
        for k in range(n_total):
            hk = h if k < n_steps else t_stop - t
            current[1] = t
            if meth == "jacobi":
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
                current[0] = None
                record(t)
    except fmi_call_exception() as exc:
        err = fail(exc)
        for sl in slaves.values():
            sl.close()
        raise err from exc
    wall = _time.perf_counter() - t0
    logs = {sl.name: sl.log.messages[-50:] for sl in slaves.values()}
    for sl in slaves.values():
        sl.close()

    t_arr = t_rec[:k_rec].copy()
    signals = {col: data[:k_rec, j].copy() for j, (col, _, _) in enumerate(rec)}
    all_params = {}
    for name, info in infos.items():
        for v in info.variables.values():
            if v.causality == "parameter":
                all_params[f"{name}.{v.name}"] = values[name].get(v.name, default_value(v))
    meta = {
        "scenario": cfg.name,
        "name": result_name,
        "kind": "co-simulation",
        "description": cfg.description,
        "config_file": str(cfg.path) if cfg.path else None,
        "fmus": {name: {"file": info.path.name, "sha256": info.sha256,
                        "exporter": info.generation_tool,
                        "model_name": info.model_description.modelName,
                        "guid": info.model_description.guid,
                        "fmi_version": info.model_description.fmiVersion}
                 for name, info in infos.items()},
        "master": {"method": meth, "order": list(cfg.order), "step": h,
                   "start_time": cfg.start_time, "stop_time": t_stop,
                   "n_steps": n_total, "record_every": record_every,
                   "init_sweeps": init_sweeps,
                   "relative_tolerance": cfg.relative_tolerance,
                   "hold": "zero-order hold of every input over a step"},
        "connections": [list(c) for c in cfg.connections],
        "parameters": all_params,
        "parameter_origin": {f"{n}.{k}": o for n, org in origin.items()
                             for k, o in org.items()},
        "signals": {col: ref for col, ref in cfg.signals.items()},
        "units": {col: variable_unit(var) for col, _, var in sig_targets},
        "n_samples": int(len(t_arr)),
        "versions": versions(),
        "wall_time_s": wall,
        "timestamp_utc": timestamp(),
        "fmu_log": logs,
        "metrics": None,
    }
    result = Result(result_name, t_arr, signals, meta)
    if write:
        write_results(result, out_dir or _sc.REPO_ROOT / "results")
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
