"""Co-simulation configurations: the file format, loading and the checks made before
any FMU is instantiated (keys, times, connections, parameter values).

Part of :mod:`pyharness.cosim` (which re-exports its public names); the file
format is described there.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Mapping

from . import scenarios as _sc
from .errors import CosimConfigError, MissingFileError, close_matches
from .fmu import variable_unit
from .tomlfile import INTEGER, NUMBER, check_keys, merge_problems, read_toml

__all__ = ["FMUSpec", "CosimConfig", "METHODS", "DEFAULT_COSIM_DIR", "load_config",
           "config_from_data"]

METHODS = ("gauss-seidel", "jacobi", "iterative")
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
    max_iterations : int
        ``"iterative"``: new guesses of a step's coupled values (Newton updates) before
        the run fails; the passes that build a Jacobian are not counted.
    iteration_tolerance : float
        ``"iterative"``: relative agreement of the coupled values that accepts a step.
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
    max_iterations: int = 50
    iteration_tolerance: float = 1e-10


_TOP_KEYS = {"name": str, "description": str, "start_time": NUMBER, "stop_time": NUMBER,
             "step": NUMBER, "method": str, "order": list, "init_iterations": INTEGER,
             "relative_tolerance": NUMBER, "output_interval": NUMBER, "fmus": dict,
             "connections": list, "signals": (list, dict), "max_iterations": INTEGER,
             "iteration_tolerance": NUMBER}
"""Schema of a co-simulation file's top level (:func:`pyharness.tomlfile.check_keys`)."""
_FMU_KEYS = {"fmu": str, "parameters": dict, "parameter_sets": list}


def _num(v):
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


def _close_text(name, candidates):
    m = close_matches(name, candidates)
    return f" (close matches: {m})" if m else " (no close match)"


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
    schema = check_keys(data, _TOP_KEYS)
    base = Path(base_dir) if base_dir else Path.cwd()
    fdir = Path(fmu_dir or _sc.DEFAULT_FMU_DIR)

    # the scenario files' number check, so both formats report problems alike
    for key, required, positive in (("stop_time", True, True), ("step", True, True),
                                    ("start_time", False, False),
                                    ("relative_tolerance", False, True),
                                    ("output_interval", False, True),
                                    ("iteration_tolerance", False, True)):
        _sc._check_number(data, key, problems, required=required, positive=positive,
                          nonnegative=not positive)
    method = data.get("method", "gauss-seidel")
    if method not in METHODS:
        problems.append(f"key 'method' = {method!r}: expected one of {', '.join(METHODS)}")
    init_it = data.get("init_iterations", 3)
    if not isinstance(init_it, int) or isinstance(init_it, bool) or init_it < 1:
        problems.append(f"key 'init_iterations' = {init_it!r}: expected an integer >= 1")
    max_it = data.get("max_iterations", 50)
    if not isinstance(max_it, int) or isinstance(max_it, bool) or max_it < 1:
        problems.append(f"key 'max_iterations' = {max_it!r}: expected an integer >= 1")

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
        schema += check_keys(spec, _FMU_KEYS, f"fmus.{fname}")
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

    problems = merge_problems(schema, problems)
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
                      path=Path(path) if path else None, max_iterations=max_it,
                      iteration_tolerance=float(data.get("iteration_tolerance", 1e-10)))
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


