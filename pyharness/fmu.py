"""FMU access of the harness: read and check an FMU, own one instance of it.

The one place where the harness touches an FMU file or an FMU instance
(runner, sweep and co-simulation all go through it):

* :func:`read_fmu` opens the archive, refuses what is not an FMU (an empty,
  truncated or random-bytes file, no or a broken ``modelDescription.xml``,
  another model than the one expected) with a one-line :class:`FMUFileError`
  naming the file, and returns an :class:`FMUInfo` (model description,
  variables by name, hash);
* :func:`check_run` checks names and start values against the model
  description before anything is instantiated (range rule below);
* :class:`FMUInstance` extracts the FMU once and owns one fmpy instance of
  it (instantiate, reset, free, once each), as fmpy's ``_FMU2`` owns its C
  instance; a failing FMI call surfaces as fmpy's typed
  :data:`FMICallException`, never as a bare ``Exception``;
* :class:`LogCollector` keeps an instance's log messages; one process-wide logger files
  them by instance, and :func:`restore_log_proxy` repairs fmpy's logging proxy.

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

import hashlib
import math
import re
import shutil
import zipfile
from dataclasses import dataclass
from pathlib import Path
from typing import Mapping

from .errors import FMUFileError, FMUNotFoundError, close_matches

__all__ = [
    "FMUInfo",
    "FMUInstance",
    "LogCollector",
    "restore_log_proxy",
    "POSITIVE_UNITS",
    "read_fmu",
    "file_sha256",
    "tunable_parameters",
    "parameter_summary",
    "recordable_variables",
    "state_variables",
    "StateSampler",
    "check_run",
    "check_model",
    "variable_unit",
    "coerce_value",
    "default_value",
    "fmi_call_exception",
    "close_matches",
]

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


def fmi_call_exception():
    """fmpy's typed exception of a failing FMI call (``fmpy.fmi1.FMICallException``).

    Imported on demand: fmpy loads ctypes and its platform checks.
    """
    from fmpy.fmi1 import FMICallException
    return FMICallException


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

    @property
    def model_name(self) -> str:
        """``modelName`` attribute of the model description."""
        return self.model_description.modelName or ""


def read_fmu(path, *, model_name=None) -> FMUInfo:
    """Read an FMU's model description and hash.

    Parameters
    ----------
    path : path-like
    model_name : str, optional
        The ``modelName`` the caller expects (the Modelica class, e.g.
        ``ArmTracking.Scenarios.ArmPD``); another model is refused.

    Returns
    -------
    FMUInfo

    Raises
    ------
    FMUNotFoundError
        If the file does not exist.
    FMUFileError
        If the file is not a zip archive, has no or an unreadable
        ``modelDescription.xml``, or is another model than ``model_name``.
    """
    p = Path(path)
    if not p.is_file():
        raise FMUNotFoundError(f"FMU {p} not found (build it with `make fmus`)")
    if p.stat().st_size == 0:
        raise FMUFileError(f"{p}: not an FMU (the file is empty)")
    if not zipfile.is_zipfile(p):
        raise FMUFileError(f"{p}: not an FMU (not a zip archive; truncated or another "
                           f"kind of file)")
    try:
        with zipfile.ZipFile(p) as z:
            if "modelDescription.xml" not in z.namelist():
                raise FMUFileError(f"{p}: not an FMU (no modelDescription.xml in the archive)")
            bad = z.testzip()
    except (zipfile.BadZipFile, OSError, EOFError) as exc:
        raise FMUFileError(f"{p}: not an FMU (broken zip archive: {exc})") from None
    if bad is not None:
        raise FMUFileError(f"{p}: broken FMU archive (CRC error in {bad})")
    import fmpy
    try:
        md = fmpy.read_model_description(str(p), validate=False)
    except Exception as exc:  # fmpy raises plain Exceptions and lxml errors for bad XML
        raise FMUFileError(f"{p}: unreadable modelDescription.xml "
                           f"({type(exc).__name__}: {' '.join(str(exc).split())})") from None
    if model_name is not None and md.modelName != model_name:
        raise FMUFileError(f"{p}: the FMU is model '{md.modelName}', expected "
                           f"'{model_name}' (rebuild it with `make fmus`)")
    return FMUInfo(p, file_sha256(p), md, {v.name: v for v in md.modelVariables})


def check_model(info: FMUInfo, stem: str):
    """Refuse an FMU that is not the model its file name promises.

    The project's contract (``modelica/fmus.toml``): ``fmus/STEM.fmu`` holds the
    class whose name, dots replaced by ``_``, is ``STEM`` (which is also its
    model identifier). A file copied over another name (an ArmCTC FMU saved
    as ``ArmTracking_Scenarios_ArmPD.fmu``) would give plausible but wrong
    results.

    Raises
    ------
    FMUFileError
    """
    md = info.model_description
    names = {(md.modelName or "").replace(".", "_")}
    for iface in (md.coSimulation, md.modelExchange):
        if iface is not None:
            names.add(iface.modelIdentifier)
    if stem not in names:
        raise FMUFileError(f"{info.path}: the FMU is model '{md.modelName}', not the model "
                           f"'{stem}' its file name promises (rebuild it with `make fmus`)")


def variable_unit(var) -> str:
    """Unit of a variable, from itself or its declared type ('' without one)."""
    if var.unit:
        return var.unit
    dt = var.declaredType
    return (getattr(dt, "unit", None) or "") if dt is not None else ""


def coerce_value(var, value):
    """``value`` as the Python type of ``var`` (int, bool or float)."""
    if var.type in ("Integer", "Enumeration"):
        return int(value)
    if var.type == "Boolean":
        return bool(value)
    return float(value)


def default_value(var):
    """A variable's start value as a Python value (None without one)."""
    if var.start is None:
        return None
    if var.type == "Boolean":
        return str(var.start).lower() in ("true", "1")
    if var.type in ("Integer", "Enumeration"):
        return int(var.start)
    if var.type == "String":
        return var.start
    return float(var.start)


def _float(s):
    try:
        return float(s)
    except (TypeError, ValueError):
        return None


def _quantity(var):
    """Name of the positive physical quantity of ``var``, or None."""
    unit = variable_unit(var)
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
            out.append({"name": v.name, "start": v.start, "unit": variable_unit(v),
                        "description": v.description or "", "variability": v.variability,
                        "min": v.min, "max": v.max})
    return out


def parameter_summary(path):
    """The generation tool and the settable parameters of an FMU, read straight from its
    ``modelDescription.xml`` with the standard library.

    For listings of many FMUs (``pyharness list``): fmpy's full reader and its import
    cost more than the listing. Everything that runs an FMU reads it with
    :func:`read_fmu`.

    Returns
    -------
    (str, list of dict)
        ``generationTool`` ('' without one) and, per parameter in model-description
        order, ``name``, ``start`` (the text of the start attribute, None without
        one), ``unit`` (its own or its declared type's) and ``description``, as
        :func:`tunable_parameters` gives them.

    Raises
    ------
    FMUFileError
        If the file is not a zip archive or its model description cannot be parsed.
    """
    import xml.etree.ElementTree as ET
    p = Path(path)
    try:
        with zipfile.ZipFile(p) as z:
            root = ET.fromstring(z.read("modelDescription.xml"))
    except KeyError:
        raise FMUFileError(f"{p}: not an FMU (no modelDescription.xml in the archive)") from None
    except (zipfile.BadZipFile, OSError, EOFError, ET.ParseError) as exc:
        raise FMUFileError(f"{p}: unreadable FMU ({type(exc).__name__}: {exc})") from None
    type_units = {t.get("name"): (t[0].get("unit") or "") for t in root.iter("SimpleType")
                  if len(t)}
    params = []
    for sv in root.iter("ScalarVariable"):
        if sv.get("causality") != "parameter":
            continue
        el = sv[0] if len(sv) else None
        unit = "" if el is None else (el.get("unit") or type_units.get(el.get("declaredType"), ""))
        params.append({"name": sv.get("name"), "start": None if el is None else el.get("start"),
                       "unit": unit, "description": sv.get("description") or ""})
    return root.get("generationTool") or "", params


def recordable_variables(info: FMUInfo):
    """Variables a run can record (``signals``): outputs, inputs and local variables.

    Parameters
    ----------
    info : FMUInfo

    Returns
    -------
    list of dict
        ``name``, ``unit``, ``description``, ``causality``: the outputs, then
        the inputs, then the local variables, each in model-description order.
    """
    rank = {"output": 0, "input": 1, "local": 2}
    found = [v for v in info.variables.values() if v.causality in rank and v.type == "Real"]
    return [{"name": v.name, "unit": variable_unit(v), "description": v.description or "",
             "causality": v.causality}
            for v in sorted(found, key=lambda v: rank[v.causality])]


def state_variables(model_description):
    """The model's states: the variables that have a derivative in modelDescription.xml
    (``ModelStructure/Derivatives``), in that order.

    Parameters
    ----------
    model_description : fmpy ModelDescription

    Returns
    -------
    list of fmpy ScalarVariable
    """
    out = []
    for unknown in model_description.derivatives:
        state = getattr(unknown.variable, "derivative", None)
        if state is not None and all(state is not s for s in out):
            out.append(state)
    return out


class StateSampler:
    """The states of a run read from its instance at a few times, for the diagnosis of a
    failure (a state that is not recorded can still be the one growing).

    Parameters
    ----------
    model_description : fmpy ModelDescription
    start_time, stop_time : float
        The run's span; :meth:`due` asks for a sample about every
        ``(stop_time - start_time) / samples`` seconds.
    samples : int
        Samples over the whole run (besides the one at the failure).
    """

    def __init__(self, model_description, start_time, stop_time, samples=64):
        states = state_variables(model_description)
        self.names = [v.name for v in states]
        self._vrs = [v.valueReference for v in states]
        self._every = max(float(stop_time) - float(start_time), 0.0) / max(int(samples), 1)
        self._next = float(start_time)
        self.times, self.values = [], []

    def __bool__(self):
        return bool(self._vrs)

    def due(self, t) -> bool:
        """Whether a sample at time ``t`` is wanted."""
        return bool(self._vrs) and t >= self._next

    def read(self, fmu, t):
        """Read every state of the fmpy instance ``fmu`` (at time ``t``); an instance that
        refuses the call (after a failed step) adds no sample.

        Returns
        -------
        bool
            Whether a sample was added.
        """
        if not self._vrs:
            return False
        try:
            values = fmu.getReal(self._vrs)
        except (fmi_call_exception(), OSError, ValueError):
            return False
        self.times.append(float(t))
        self.values.append([float(x) for x in values])
        self._next = float(t) + self._every
        return True

    def history(self):
        """``(t, {state: values})`` of every sample, in time order."""
        import numpy as np
        v = np.asarray(self.values, dtype=float).reshape(len(self.times), len(self.names))
        return (np.asarray(self.times, dtype=float),
                {n: v[:, j] for j, n in enumerate(self.names)})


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
            close = close_matches(name, params)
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
            close = close_matches(s, [n for n, v in variables.items()
                                      if v.causality in ("output", "local")])
            problems.append(f"unknown signal '{s}'"
                            + (f" (close matches: {close})" if close else " (no close match)"))
    for name, spec in (inputs or {}).items():
        var = variables.get(name)
        if var is None or var.causality != "input":
            cands = [n for n, v in variables.items() if v.causality == "input"]
            close = close_matches(name, cands)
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
    unit = variable_unit(var)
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


# -------------------------------------------------------------------- logs

class LogCollector:
    """fmi2 logger callback keeping the FMU's messages (``status category: message``)."""

    _STATUS = {0: "OK", 1: "Warning", 2: "Discard", 3: "Error", 4: "Fatal", 5: "Pending"}

    def __init__(self):
        self.messages = []
        self.tee = None
        """An open text file each message is also written to (and flushed), so a process
        killed in a hung FMU call leaves its log behind (sweeps); None: memory only."""

    def __call__(self, env, instance_name, status, category, message):
        def txt(b):
            return b.decode(errors="replace") if isinstance(b, bytes) else str(b)
        line = f"{self._STATUS.get(status, status)} {txt(category)}: {txt(message)}"
        self.messages.append(line)
        if self.tee is not None:
            self.tee.write(line + "\n")
            self.tee.flush()


class _LogDispatch:
    """The one fmi2 logger of the process: hands each message to the collector of the
    instance it came from, found by the ``componentEnvironment`` the instance was
    created with.

    fmpy formats variadic messages in a native proxy that keeps ONE global pointer to the
    Python logger registered last (``fmpy.logging.addLoggerProxy``), used by every FMU of
    the process, including those on fmpy's default callbacks. A logger made per instance
    is freed with its instance, and the next FMU that logs calls freed memory. This
    logger lives as long as the process, so the proxy always points at a live function,
    and messages reach their own instance's collector whatever was registered since.
    Messages of instances it does not know (fmpy's default callbacks carry no
    environment) are printed, as fmpy's default logger does.
    """

    _STATUS = {0: "OK", 1: "WARNING", 2: "DISCARD", 3: "ERROR", 4: "FATAL", 5: "PENDING"}

    def __init__(self):
        self.collectors = {}
        self._next = 1
        self._cfunc = None

    def __call__(self, env, instance_name, status, category, message):
        collector = self.collectors.get(env) if env else None
        if collector is not None:
            collector(env, instance_name, status, category, message)
        else:
            text = message.decode(errors="replace") if isinstance(message, bytes) \
                else str(message)
            print(f"[{self._STATUS.get(status, status)}] {text}")

    def register(self, collector):
        """A new environment key for ``collector`` (an int, never 0)."""
        key = self._next
        self._next += 1
        self.collectors[key] = collector
        return key

    def release(self, key):
        self.collectors.pop(key, None)

    def _logger(self):
        from fmpy.fmi2 import fmi2CallbackLoggerTYPE
        if self._cfunc is None:
            self._cfunc = fmi2CallbackLoggerTYPE(self)
        return self._cfunc

    def callbacks(self, key):
        """fmi2CallbackFunctions whose logger is this dispatcher and whose
        componentEnvironment is ``key``; the native proxy is pointed at this dispatcher."""
        from ctypes import c_void_p

        from fmpy import calloc, free
        from fmpy.fmi2 import (fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE,
                               fmi2CallbackFunctions)
        cb = fmi2CallbackFunctions()
        cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        cb.componentEnvironment = c_void_p(key)
        _point_proxy(cb, self._logger())
        return cb


_DISPATCH = _LogDispatch()


def _point_proxy(cb, logger):
    """Set ``cb.logger`` and let fmpy's native proxy format for ``logger`` (the proxy
    then stands in ``cb.logger``)."""
    cb.logger = logger
    try:
        from ctypes import byref

        from fmpy.logging import addLoggerProxy
    except (ImportError, OSError, AttributeError):
        return  # no proxy: raw (unformatted) messages still arrive
    addLoggerProxy(byref(cb))


def restore_log_proxy():
    """Point fmpy's native logging proxy back at the process's one live logger.

    Call it once code that instantiated an FMU with a ``logger=`` callback of its own
    (``fmpy.simulate_fmu(..., logger=f)``) has freed that instance: until then, every FMU
    that logs through the proxy calls the freed callback. :class:`FMUInstance` does it
    at every instantiation.
    """
    from fmpy.fmi2 import fmi2CallbackFunctions
    # the proxy keeps the logger's pointer, not the structure: a temporary one will do
    _point_proxy(fmi2CallbackFunctions(), _DISPATCH._logger())


# ---------------------------------------------------------------- instance

def _set_values(fmu, variables, values):
    by_type = {}
    for name, value in values.items():
        var = variables[name]
        by_type.setdefault(var.type, ([], []))
        by_type[var.type][0].append(var.valueReference)
        by_type[var.type][1].append(coerce_value(var, value))
    for t, (vrs, vals) in by_type.items():
        if t == "Real":
            fmu.setReal(vrs, vals)
        elif t in ("Integer", "Enumeration"):
            fmu.setInteger(vrs, vals)
        elif t == "Boolean":
            fmu.setBoolean(vrs, vals)
        else:
            fmu.setString(vrs, vals)


class FMUInstance:
    """One extracted FMU and one fmpy instance of it, freed once.

    Parameters
    ----------
    info : FMUInfo
    fmi_type : {"CoSimulation", "ModelExchange"}
    instance_name : str, optional
        Instance name passed to ``fmi2Instantiate`` (default: the model
        identifier).

    Attributes
    ----------
    fmu : fmpy.fmi2.FMU2Slave or FMU2Model
        The fmpy instance (None once closed).
    unzipdir : str
        Folder the FMU was extracted into (removed by :meth:`close`).
    log : LogCollector
        The instance's messages (every instance has its own, also when several
        live at once: the process's one logger files them by instance).
    created : int
        Number of ``fmi2Instantiate`` calls made (one more after every
        reset the FMU refused).
    """

    def __init__(self, info: FMUInfo, fmi_type="CoSimulation", *, instance_name=None):
        import fmpy
        self.info = info
        self.fmi_type = fmi_type
        self.instance_name = instance_name
        self.log = LogCollector()
        self.created = 0
        self.fmu = None
        self._key = None        # the log dispatcher's key of this instance
        self._callbacks = None
        self.unzipdir = fmpy.extract(str(info.path))
        try:
            self.fmu = self._instantiate()
        except BaseException:
            shutil.rmtree(self.unzipdir, ignore_errors=True)
            self.unzipdir = None
            raise

    def _instantiate(self):
        md = self.info.model_description
        self.created += 1
        from fmpy.fmi2 import FMU2Model, FMU2Slave
        cs = self.fmi_type == "CoSimulation"
        ident = (md.coSimulation if cs else md.modelExchange).modelIdentifier
        cls = FMU2Slave if cs else FMU2Model
        fmu = cls(guid=md.guid, unzipDirectory=self.unzipdir, modelIdentifier=ident,
                  instanceName=self.instance_name or ident)
        if self._key is None:
            self._key = _DISPATCH.register(self.log)
        self._callbacks = _DISPATCH.callbacks(self._key)  # must outlive the instance
        fmu.instantiate(callbacks=self._callbacks, loggingOn=False)
        return fmu

    def set_values(self, values):
        """Set parameter or input values by name (grouped by type, one call each).

        Parameters
        ----------
        values : mapping of str to number or bool
        """
        _set_values(self.fmu, self.info.variables, values)

    def reset(self):
        """``fmi2Reset``; a fresh instance when the FMU refuses the reset.

        Returns
        -------
        bool
            True when the FMU was reset, False when it was instantiated anew.
        """
        exc_type = fmi_call_exception()
        restore_log_proxy()   # another logger may have been registered since
        try:
            self.fmu.reset()
            return True
        except exc_type:
            self._free_quietly()
            self.fmu = self._instantiate()
            return False

    def terminate_quietly(self):
        """``fmi2Terminate``, ignoring a refusal (after a failed step it may be)."""
        if self.fmu is None:
            return
        try:
            self.fmu.terminate()
        except fmi_call_exception():
            pass

    def _free_quietly(self):
        fmu, self.fmu = self.fmu, None
        if fmu is None:
            return
        try:
            fmu.freeInstance()
        except fmi_call_exception():
            pass  # the instance is unusable either way

    def close(self):
        """Free the instance and remove the extracted folder; a second call does nothing
        (a second fmi2FreeInstance would free freed memory)."""
        self._free_quietly()
        if self._key is not None:
            _DISPATCH.release(self._key)
            self._key = None
        if self.unzipdir:
            shutil.rmtree(self.unzipdir, ignore_errors=True)
            self.unzipdir = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False
