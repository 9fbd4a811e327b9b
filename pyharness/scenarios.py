"""Scenario and parameter-set files: loading and schema checks.

A scenario is data, one TOML file per scenario in ``scenarios/``; the named
parameter sets live once in ``scenarios/parameter_sets.toml``. Files are read
with :mod:`tomllib` only (no ``eval``, no pickle), so a scenario file cannot
run code.

Scenario file keys
------------------
``fmu`` (str, required)
    FMU file stem, e.g. ``"ArmTracking_Scenarios_MotorStep"``.
``stop_time`` (float > 0, required)
    Simulated time [s].
``signals`` (list of str, required, non-empty)
    Variables recorded into the CSV, after the ``time`` column.
``description`` (str), ``start_time`` (float >= 0, default 0)
``interface`` (``"cs"`` default, or ``"me"``)
    FMI interface: Co-Simulation or Model Exchange (fmpy's CVode).
``relative_tolerance`` (float > 0), ``output_interval`` (float > 0)
    Default: the FMU's ``DefaultExperiment``.
``parameter_sets`` (list of str)
    Names from ``parameter_sets.toml``, applied in order (later wins).
``parameters`` (table name -> number or bool)
    Scenario-specific values applied after the sets.
``inputs`` (table name -> {time = [...], values = [...]})
    Piecewise-linear input signals; a repeated time marks a step.
``metrics`` (table)
    ``trajectory = "pick_and_place"`` enables the tracking metrics;
    ``band`` (float > 0) is the recovery band [rad].

Parameter-set file
------------------
One table per set: ``description`` (str), ``values`` (table) and/or
``from_reference`` (list of ``{source = "motor.accurate", prefix = "plant_",
only = [...]}``), which copies a set of :mod:`pyharness.reference.params`
so that the thesis numbers are typed once. Explicit ``values`` win over
``from_reference``.
"""

from __future__ import annotations

import math
import re
import tomllib
from dataclasses import dataclass, field
from pathlib import Path
from types import MappingProxyType
from typing import Iterable, Mapping

from .errors import MissingFileError, ScenarioError, SchemaError, close_matches
from .tomlfile import NUMBER, check_keys, merge_problems, type_name as _type_name

__all__ = [
    "ScenarioError",
    "SchemaError",
    "Scenario",
    "ParameterSet",
    "REPO_ROOT",
    "DEFAULT_SCENARIO_DIR",
    "STUDY_DIR",
    "load_study_scenario",
    "load_named_scenario",
    "DEFAULT_FMU_DIR",
    "PARAMETER_SETS_FILE",
    "load_parameter_sets",
    "load_scenario",
    "load_scenarios",
    "validate_scenario_data",
    "validate_parameter_set_data",
    "known_fmu_stems",
    "resolve_parameters",
]

REPO_ROOT = Path(__file__).resolve().parents[1]
DEFAULT_SCENARIO_DIR = REPO_ROOT / "scenarios"
STUDY_DIR = DEFAULT_SCENARIO_DIR / "studies"
"""Scenarios beside the regression ones (no committed reference; judged by their own tests)."""
DEFAULT_FMU_DIR = REPO_ROOT / "fmus"
PARAMETER_SETS_FILE = "parameter_sets.toml"
_FMU_LIST = REPO_ROOT / "modelica" / "fmus.toml"


@dataclass(frozen=True)
class ParameterSet:
    """A named set of parameter values.

    Attributes
    ----------
    name : str
    description : str
    values : Mapping[str, float]
        Resolved values (``from_reference`` expanded, ``values`` applied).
    """

    name: str
    description: str
    values: Mapping[str, float]


@dataclass(frozen=True)
class Scenario:
    """A validated scenario.

    Attributes mirror the file's keys (see the module docstring); ``path`` is
    the file it came from and ``name`` its stem.
    """

    name: str
    fmu: str
    stop_time: float
    signals: tuple
    path: Path | None = None
    description: str = ""
    start_time: float = 0.0
    interface: str = "cs"
    relative_tolerance: float | None = None
    output_interval: float | None = None
    parameter_sets: tuple = ()
    parameters: Mapping[str, float] = field(default_factory=lambda: MappingProxyType({}))
    inputs: Mapping[str, Mapping[str, tuple]] = field(
        default_factory=lambda: MappingProxyType({}))
    metrics: Mapping[str, object] = field(default_factory=lambda: MappingProxyType({}))

    @property
    def fmi_type(self) -> str:
        """fmpy's name of the interface: ``CoSimulation`` or ``ModelExchange``."""
        return "ModelExchange" if self.interface == "me" else "CoSimulation"


# ----------------------------------------------------------------- schema

_NAME_RE = re.compile(r"^[A-Za-z_][A-Za-z0-9_.\[\],]*$")
_STEM_RE = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*$")


def _is_number(v) -> bool:
    # bool is an int subclass: a TOML `true` is not a stop time
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


def _check_number(data, key, problems, *, required=False, positive=False,
                  nonnegative=False):
    if key not in data:
        if required:
            problems.append(f"key '{key}': missing (required)")
        return
    v = data[key]
    if not _is_number(v):
        problems.append(f"key '{key}': expected a finite number, got {_type_name(v)} {v!r}")
    elif positive and v <= 0:
        problems.append(f"key '{key}': must be > 0, got {v!r}")
    elif nonnegative and v < 0:
        problems.append(f"key '{key}': must be >= 0, got {v!r}")


def _check_values_table(values, key, problems):
    if not isinstance(values, dict):
        problems.append(f"key '{key}': expected a table of name = number, "
                        f"got {_type_name(values)}")
        return
    for name, v in values.items():
        if not _NAME_RE.match(name):
            problems.append(f"key '{key}.{name}': not a valid variable name")
        if not (_is_number(v) or isinstance(v, bool)):
            problems.append(f"key '{key}.{name}': expected a number or boolean, "
                            f"got {_type_name(v)} {v!r}")


_SCENARIO_KEYS = {"name": str, "description": str, "fmu": str, "stop_time": NUMBER,
                  "start_time": NUMBER, "interface": str, "relative_tolerance": NUMBER,
                  "output_interval": NUMBER, "signals": list, "parameter_sets": list,
                  "parameters": dict, "inputs": dict, "metrics": dict}
"""Schema of a scenario file's top level (:func:`pyharness.tomlfile.check_keys`)."""
_METRICS_KEYS = {"trajectory": str, "band": NUMBER}
_SET_KEYS = {"description": str, "values": dict, "from_reference": list}
_REF_KEYS = {"source": str, "prefix": str, "only": list}


def validate_scenario_data(data, *, known_fmus=None, known_sets=None, stem=None):
    """Check a parsed scenario file against the schema.

    Parameters
    ----------
    data : dict
        Parsed TOML.
    known_fmus : iterable of str, optional
        Allowed FMU stems; not checked when ``None``.
    known_sets : iterable of str, optional
        Defined parameter-set names; not checked when ``None``.
    stem : str, optional
        File stem; a ``name`` key, when given, must equal it.

    Returns
    -------
    list of str
        Problems, each naming the key; empty when the data is valid.
    """
    if not isinstance(data, dict):
        return ["top level: expected a table"]
    schema = check_keys(data, _SCENARIO_KEYS)
    if isinstance(data.get("metrics"), dict):
        schema += check_keys(data["metrics"], _METRICS_KEYS, "metrics")
    return merge_problems(schema, _scenario_problems(data, known_fmus, known_sets, stem))


def _scenario_problems(data, known_fmus, known_sets, stem):
    problems = []

    if "name" in data:
        if not isinstance(data["name"], str):
            problems.append(f"key 'name': expected a string, got {_type_name(data['name'])}")
        elif stem is not None and data["name"] != stem:
            problems.append(f"key 'name': '{data['name']}' differs from the file name '{stem}'")
    if "description" in data and not isinstance(data["description"], str):
        problems.append(f"key 'description': expected a string, "
                        f"got {_type_name(data['description'])}")

    if "fmu" not in data:
        problems.append("key 'fmu': missing (required)")
    elif not isinstance(data["fmu"], str) or not _STEM_RE.match(data["fmu"]):
        problems.append(f"key 'fmu': expected an FMU file stem (letters, digits, _), "
                        f"got {data['fmu']!r}")
    elif known_fmus is not None:
        known = sorted(set(known_fmus))
        if data["fmu"] not in known:
            close = _close(data["fmu"], known)
            problems.append(f"key 'fmu': unknown FMU '{data['fmu']}'"
                            + (f" (did you mean {close}?)" if close else
                               f" (known: {', '.join(known) or 'none'})"))

    _check_number(data, "stop_time", problems, required=True, positive=True)
    _check_number(data, "start_time", problems, nonnegative=True)
    if _is_number(data.get("stop_time")) and _is_number(data.get("start_time")):
        if data["start_time"] >= data["stop_time"]:
            problems.append("key 'start_time': must be smaller than stop_time")
    _check_number(data, "relative_tolerance", problems, positive=True)
    _check_number(data, "output_interval", problems, positive=True)
    if _is_number(data.get("output_interval")) and _is_number(data.get("stop_time")) \
            and _is_number(data.get("start_time", 0.0)) and data["output_interval"] > 0:
        span = data["stop_time"] - data.get("start_time", 0.0)
        if span > 0 and data["output_interval"] > span:
            problems.append(f"key 'output_interval': {data['output_interval']:g} s is longer "
                            f"than the run ({span:g} s from start_time to stop_time); the "
                            f"result would hold only its first and last sample")
    if "interface" in data and data["interface"] not in ("cs", "me"):
        problems.append(f"key 'interface': expected 'cs' or 'me', got {data['interface']!r}")

    if "signals" not in data:
        problems.append("key 'signals': missing (required)")
    else:
        sig = data["signals"]
        if not isinstance(sig, list) or not sig or not all(isinstance(s, str) for s in sig):
            problems.append(f"key 'signals': expected a non-empty array of strings, "
                            f"got {_type_name(sig)} {sig!r}")
        else:
            if "time" in sig:
                problems.append("key 'signals': 'time' is always recorded; do not list it")
            dup = sorted({s for s in sig if sig.count(s) > 1})
            if dup:
                problems.append(f"key 'signals': duplicated {', '.join(dup)}")

    if "parameter_sets" in data:
        ps = data["parameter_sets"]
        if not isinstance(ps, list) or not all(isinstance(s, str) for s in ps):
            problems.append(f"key 'parameter_sets': expected an array of strings, "
                            f"got {_type_name(ps)} {ps!r}")
        elif known_sets is not None:
            known = sorted(set(known_sets))
            for s in ps:
                if s not in known:
                    close = _close(s, known)
                    problems.append(f"key 'parameter_sets': unknown set '{s}'"
                                    + (f" (did you mean {close}?)" if close else ""))
    if "parameters" in data:
        _check_values_table(data["parameters"], "parameters", problems)

    if "inputs" in data:
        inp = data["inputs"]
        if not isinstance(inp, dict):
            problems.append(f"key 'inputs': expected a table, got {_type_name(inp)}")
        else:
            for name, spec in inp.items():
                k = f"inputs.{name}"
                if not isinstance(spec, dict) or set(spec) != {"time", "values"}:
                    problems.append(f"key '{k}': expected a table with exactly "
                                    f"'time' and 'values' arrays")
                    continue
                t, v = spec["time"], spec["values"]
                if not (isinstance(t, list) and isinstance(v, list) and t
                        and all(_is_number(x) for x in t) and all(_is_number(x) for x in v)):
                    problems.append(f"key '{k}': 'time' and 'values' must be non-empty "
                                    f"arrays of numbers")
                elif len(t) != len(v):
                    problems.append(f"key '{k}': 'time' has {len(t)} entries, "
                                    f"'values' {len(v)}")
                elif any(b < a for a, b in zip(t, t[1:])):
                    problems.append(f"key '{k}.time': must be non-decreasing")

    if "metrics" in data:
        m = data["metrics"]
        if not isinstance(m, dict):
            problems.append(f"key 'metrics': expected a table, got {_type_name(m)}")
        else:
            if "trajectory" in m and m["trajectory"] != "pick_and_place":
                problems.append(f"key 'metrics.trajectory': expected 'pick_and_place', "
                                f"got {m['trajectory']!r}")
            if "band" in m:
                _check_number(m, "band", problems, positive=True)
    return problems


def validate_parameter_set_data(data):
    """Check a parsed parameter-set file against the schema.

    Parameters
    ----------
    data : dict
        Parsed TOML, one table per set.

    Returns
    -------
    list of str
        Problems, each naming the set and key.
    """
    problems = []
    if not isinstance(data, dict):
        return ["top level: expected a table"]
    for name, spec in data.items():
        if not _STEM_RE.match(name):
            problems.append(f"set '{name}': not a valid set name")
        if not isinstance(spec, dict):
            problems.append(f"set '{name}': expected a table, got {_type_name(spec)}")
            continue
        schema = check_keys(spec, _SET_KEYS, name)
        problems += schema
        if schema:
            continue
        if "values" in spec:
            _check_values_table(spec["values"], f"{name}.values", problems)
        refs = spec.get("from_reference", [])
        if not isinstance(refs, list):
            problems.append(f"key '{name}.from_reference': expected an array of tables")
            continue
        for i, ref in enumerate(refs):
            k = f"{name}.from_reference[{i}]"
            if not isinstance(ref, dict):
                problems.append(f"key '{k}': expected a table")
                continue
            problems += check_keys(ref, _REF_KEYS, k)
            src = ref.get("source")
            if src not in _REFERENCE_SOURCES:
                problems.append(f"key '{k}.source': expected one of "
                                f"{', '.join(sorted(_REFERENCE_SOURCES))}, got {src!r}")
            if not isinstance(ref.get("prefix", ""), str):
                problems.append(f"key '{k}.prefix': expected a string")
            only = ref.get("only")
            if only is not None and (not isinstance(only, list)
                                     or not all(isinstance(s, str) for s in only)):
                problems.append(f"key '{k}.only': expected an array of strings")
            elif only is not None and src in _REFERENCE_SOURCES:
                fields = _REFERENCE_SOURCES[src]()
                for s in only:
                    if s not in fields:
                        problems.append(f"key '{k}.only': '{s}' is not a field of {src} "
                                        f"({', '.join(fields)})")
    return problems


# ------------------------------------------------- reference parameter sets

def _motor_fields(p):
    # the Modelica scenarios have one motor constant K for Kb = Km (Table 3.1)
    if p.Kb != p.Km:
        raise ScenarioError(f"reference motor set has Kb = {p.Kb} != Km = {p.Km}; "
                            f"the scenario models use one constant K")
    return {"R": p.R, "L": p.L, "K": p.Km, "Jm": p.Jm, "Bm": p.Bm}


def _reference_fields(source):
    from .reference import params as rp
    kind, _, which = source.partition(".")
    if kind == "motor":
        return _motor_fields(rp.PARAMETER_SETS["motor"][which])
    if kind == "arm":
        return dict(rp.PARAMETER_SETS["arm"][which].as_dict())
    if kind == "gears":
        return {"r1": rp.GEAR_RATIOS[0], "r2": rp.GEAR_RATIOS[1]}
    if kind == "disturbance":
        d = rp.DISTURBANCE
        return {"tau1": d["tau"][0], "tau2": d["tau"][1], "startTime": d["start_time"]}
    raise KeyError(source)


_REFERENCE_SOURCES = {
    s: (lambda s=s: _reference_fields(s))
    for s in ("motor.nominal", "motor.inaccurate", "motor.accurate",
              "arm.nominal", "arm.inaccurate", "arm.accurate", "gears", "disturbance")
}


def _expand_set(name, spec):
    values = {}
    for ref in spec.get("from_reference", []):
        fields = _reference_fields(ref["source"])
        only = ref.get("only")
        for k, v in fields.items():
            if only is None or k in only:
                values[ref.get("prefix", "") + k] = float(v)
    values.update(spec.get("values", {}))
    return ParameterSet(name, spec.get("description", ""), MappingProxyType(values))


# ------------------------------------------------------------------ loading

def _read_toml(path: Path):
    from .tomlfile import read_toml
    return read_toml(path, SchemaError)


def load_parameter_sets(scenario_dir=None):
    """Load and validate ``parameter_sets.toml``.

    Parameters
    ----------
    scenario_dir : path-like, optional
        Folder holding the file; default ``scenarios/`` of the repository.

    Returns
    -------
    dict of str to ParameterSet

    Raises
    ------
    SchemaError
        With every problem of the file.
    """
    path = Path(scenario_dir or DEFAULT_SCENARIO_DIR) / PARAMETER_SETS_FILE
    data = _read_toml(path)
    problems = validate_parameter_set_data(data)
    if problems:
        raise SchemaError(problems, source=str(path))
    return {name: _expand_set(name, spec) for name, spec in data.items()}


def known_fmu_stems(fmu_dir=None, fmu_list=None):
    """FMU stems a scenario may name.

    The union of the ``*.fmu`` files in ``fmu_dir`` and of the class names
    listed in ``modelica/fmus.toml`` (dots replaced by ``_``).

    Parameters
    ----------
    fmu_dir : path-like, optional
    fmu_list : path-like, optional
        Default ``modelica/fmus.toml``; ignored when absent.

    Returns
    -------
    set of str
    """
    stems = {p.stem for p in Path(fmu_dir or DEFAULT_FMU_DIR).glob("*.fmu")}
    lst = Path(fmu_list) if fmu_list is not None else _FMU_LIST
    if lst.is_file():
        try:
            data = tomllib.loads(lst.read_text())
        except tomllib.TOMLDecodeError:
            data = {}

        # the exporter owns this file's layout: take every dotted class name in it
        def walk(x):
            if isinstance(x, str):
                if re.fullmatch(r"[A-Za-z_]\w*(\.[A-Za-z_]\w*)+", x):
                    stems.add(x.replace(".", "_"))
            elif isinstance(x, dict):
                for k, v in x.items():
                    walk(k)
                    walk(v)
            elif isinstance(x, list):
                for v in x:
                    walk(v)
        walk(data)
    return stems


def load_scenario(path_or_name, scenario_dir=None, *, known_fmus=None,
                  parameter_sets=None):
    """Load and validate one scenario file.

    Parameters
    ----------
    path_or_name : str or path-like
        A ``.toml`` path, or a scenario name looked up in ``scenario_dir``.
    scenario_dir : path-like, optional
    known_fmus : iterable of str, optional
        Allowed FMU stems; default :func:`known_fmu_stems` (not checked if
        that is empty).
    parameter_sets : dict, optional
        Defined sets; default loaded from ``scenario_dir``.

    Returns
    -------
    Scenario

    Raises
    ------
    SchemaError
        Listing every problem, prefixed with the file name.
    FileNotFoundError
        If the scenario does not exist (the message lists close names).
    """
    sdir = Path(scenario_dir or DEFAULT_SCENARIO_DIR)
    p = Path(path_or_name)
    if p.suffix != ".toml":
        p = sdir / f"{path_or_name}.toml"
        if not p.is_file():
            names = [q.stem for q in sdir.glob("*.toml") if q.name != PARAMETER_SETS_FILE]
            close = _close(str(path_or_name), names)
            raise MissingFileError(
                f"no scenario '{path_or_name}' in {sdir}"
                + (f" (did you mean {close}?)" if close else
                   f" (known: {', '.join(sorted(names)) or 'none'})"))
    if parameter_sets is None:
        parameter_sets = load_parameter_sets(p.parent)
    if known_fmus is None:
        known_fmus = known_fmu_stems() or None
    data = _read_toml(p)
    problems = validate_scenario_data(data, known_fmus=known_fmus,
                                      known_sets=parameter_sets, stem=p.stem)
    if problems:
        raise SchemaError(problems, source=str(p))
    return _build(p, data)


def load_study_scenario(name, *, known_fmus=None):
    """Load a scenario of ``scenarios/studies/`` by name; its parameter sets are those of
    ``scenarios/`` (the study folder has no ``parameter_sets.toml`` of its own)."""
    return load_scenario(STUDY_DIR / f"{name}.toml", known_fmus=known_fmus,
                         parameter_sets=load_parameter_sets(DEFAULT_SCENARIO_DIR))


def load_named_scenario(name, scenario_dir=None, *, known_fmus=None):
    """A scenario by name from ``scenario_dir`` (default ``scenarios/``) or, when it is not
    there and no folder was given, from ``scenarios/studies/`` (:func:`load_study_scenario`)."""
    if scenario_dir is None and not (DEFAULT_SCENARIO_DIR / f"{name}.toml").is_file() \
            and (STUDY_DIR / f"{name}.toml").is_file():
        return load_study_scenario(name, known_fmus=known_fmus)
    return load_scenario(name, scenario_dir, known_fmus=known_fmus)


def _build(path, data):
    inputs = {k: MappingProxyType({"time": tuple(float(x) for x in v["time"]),
                                   "values": tuple(float(x) for x in v["values"])})
              for k, v in data.get("inputs", {}).items()}
    return Scenario(
        name=path.stem, fmu=data["fmu"], stop_time=float(data["stop_time"]),
        signals=tuple(data["signals"]), path=path,
        description=data.get("description", ""),
        start_time=float(data.get("start_time", 0.0)),
        interface=data.get("interface", "cs"),
        relative_tolerance=(float(data["relative_tolerance"])
                            if "relative_tolerance" in data else None),
        output_interval=(float(data["output_interval"])
                         if "output_interval" in data else None),
        parameter_sets=tuple(data.get("parameter_sets", ())),
        parameters=MappingProxyType(dict(data.get("parameters", {}))),
        inputs=MappingProxyType(inputs),
        metrics=MappingProxyType(dict(data.get("metrics", {}))),
    )


def load_scenarios(scenario_dir=None, *, known_fmus=None):
    """Load every scenario of a folder.

    Parameters
    ----------
    scenario_dir : path-like, optional
    known_fmus : iterable of str, optional

    Returns
    -------
    dict of str to Scenario
        Sorted by name.

    Raises
    ------
    SchemaError
        Carrying the problems of every bad file at once.
    """
    sdir = Path(scenario_dir or DEFAULT_SCENARIO_DIR)
    sets = load_parameter_sets(sdir)
    out, problems = {}, []
    for p in sorted(sdir.glob("*.toml")):
        if p.name == PARAMETER_SETS_FILE:
            continue
        try:
            out[p.stem] = load_scenario(p, known_fmus=known_fmus, parameter_sets=sets)
        except SchemaError as exc:
            problems.append(str(exc))
    if problems:
        raise SchemaError(problems)
    return out


def resolve_parameters(scenario, parameter_sets, *, extra_sets=(), overrides=None):
    """Parameter values of a run, with where each value came from.

    Order (later wins): the scenario's ``parameter_sets``, its own
    ``parameters``, then ``extra_sets`` and finally ``overrides``.

    Parameters
    ----------
    scenario : Scenario
    parameter_sets : dict of str to ParameterSet
    extra_sets : sequence of str, optional
    overrides : mapping, optional

    Returns
    -------
    values : dict
        Name -> value.
    origin : dict
        Name -> ``"set:NAME"``, ``"scenario"`` or ``"override"``.

    Raises
    ------
    ScenarioError
        If an extra set is not defined.
    """
    values, origin = {}, {}
    missing = [s for s in extra_sets if s not in parameter_sets]
    if missing:
        raise ScenarioError([f"unknown parameter set '{s}'"
                             + (f" (did you mean {c}?)" if (c := _close(s, parameter_sets))
                                else f" (known: {', '.join(sorted(parameter_sets))})")
                             for s in missing], source=scenario.name)

    def apply(src, label):
        for k, v in src.items():
            values[k] = v
            origin[k] = label

    for s in scenario.parameter_sets:
        apply(parameter_sets[s].values, f"set:{s}")
    apply(scenario.parameters, "scenario")
    for s in extra_sets:
        apply(parameter_sets[s].values, f"set:{s}")
    apply(overrides or {}, "override")
    return values, origin


def _close(name: str, candidates: Iterable[str]) -> str:
    return close_matches(name, candidates)
