"""Co-Simulation run of one FMU instance, outputs recorded into preallocated buffers.

:func:`simulate_cs` does what ``fmpy.simulate_fmu(..., fmi_type="CoSimulation")``
does for a run without inputs -- the same initialization calls (fmpy's own
``apply_start_values``), the same communication points computed by the same
arithmetic, so the same ``fmi2DoStep`` calls and bit-for-bit the same values --
but its loop over the output points calls ``fmi2DoStep`` and ``fmi2GetReal``
(``fmi2GetInteger``, ``fmi2GetBoolean``) directly through ctypes prototypes of
its own, with the value references in one array per type and every value
written straight into a NumPy buffer allocated once for the whole run.
fmpy's loop builds a Python tuple per output point and checks every call
through its wrapper: some 30-100 us per point.  The loop itself runs in C
(``cs_loop.c``, compiled once with the C compiler the exporter uses and kept
in ``~/.cache/pyharness``, or ``$PYHARNESS_CACHE``): well under 1 us per
point besides the FMU's own work; without a compiler the same loop runs in
Python through the same ctypes prototypes (2-3 us per point).

Runs with inputs, Model Exchange runs and FMI versions other than 2.0 stay
with fmpy (:func:`supports` says which).
"""

from __future__ import annotations

import ctypes
import hashlib
import os
import subprocess
import tempfile
from math import isclose
from pathlib import Path

import numpy as np

__all__ = ["supports", "communication_points", "simulate_cs"]

_OK, _WARNING, _DISCARD = 0, 1, 2
_FMI2_TERMINATED = 3          # fmi2StatusKind fmi2Terminated
_FMI2_LAST_SUCCESSFUL = 2     # fmi2StatusKind fmi2LastSuccessfulTime

_DTYPES = (("Real", np.float64, ctypes.c_double, "fmi2GetReal"),
           ("Integer", np.int32, ctypes.c_int, "fmi2GetInteger"),
           ("Boolean", np.int32, ctypes.c_int, "fmi2GetBoolean"))


_NATIVE = None     # the compiled loop: a ctypes function, False when unavailable


def native_loop():
    """The C loop (``cs_loop.c``) as a ctypes function, compiled on first use into
    the cache folder (named by the source's hash; written under a temporary name and
    renamed, so concurrent workers do not see half a file); None without a compiler."""
    global _NATIVE
    if _NATIVE is None:
        _NATIVE = _build_native() or False
    return _NATIVE or None


def _build_native():
    src = Path(__file__).with_name("cs_loop.c")
    try:
        code = src.read_bytes()
    except OSError:
        return None
    cache = Path(os.environ.get("PYHARNESS_CACHE")
                 or Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache")
                 / "pyharness")
    so = cache / f"cs_loop-{hashlib.sha256(code).hexdigest()[:16]}.so"
    if not so.is_file():
        try:
            cache.mkdir(parents=True, exist_ok=True)
            fd, tmp = tempfile.mkstemp(suffix=".so", dir=cache)
            os.close(fd)
            cc = os.environ.get("CC", "gcc")
            proc = subprocess.run([cc, "-shared", "-fPIC", "-O2", str(src), "-o", tmp],
                                  capture_output=True)
            if proc.returncode != 0:
                os.unlink(tmp)
                return None
            os.replace(tmp, so)
        except OSError:   # no compiler, no writable cache folder
            return None
    try:
        fn = ctypes.CDLL(str(so)).cs_loop_run
    except OSError:
        return None
    p = ctypes.c_void_p
    fn.argtypes = [p, p, p, ctypes.c_long, ctypes.c_int, p, p, p, p, p, p, p, p]
    fn.restype = ctypes.c_int
    return fn


def supports(model_description, fmi_type, inputs) -> bool:
    """True when :func:`simulate_cs` can run this case (FMI 2.0 CS, no inputs)."""
    return (fmi_type == "CoSimulation" and not inputs
            and model_description.fmiVersion == "2.0"
            and model_description.coSimulation is not None)


def communication_points(start_time, stop_time, output_interval, variable_step=True):
    """The times fmpy's Co-Simulation loop stops at (``simulateCS`` without inputs).

    The same floating-point expressions in the same order: a regular point is
    ``start_time + (k + 1) * output_interval``; the last one is moved onto the
    stop time when it would pass it (or dropped when the FMU cannot vary its
    communication step size).

    Returns
    -------
    list of float
        ``start_time`` first.
    """
    times = [start_time]
    time = start_time
    n_steps = 0
    while not (time > stop_time or isclose(time, stop_time)):
        next_regular = start_time + (n_steps + 1) * output_interval
        nxt = next_regular
        if nxt > stop_time and not isclose(nxt, stop_time):
            if not variable_step:
                break
            nxt = stop_time
        time = nxt
        times.append(time)
        if isclose(time, next_regular):
            n_steps += 1
    return times


def _columns(model_description, output):
    """fmpy's Recorder columns: per type (Real, Integer, Boolean) the recorded
    variables in modelDescription order, with their value references."""
    wanted = set(output)
    by_type = {t: ([], []) for t, *_ in _DTYPES}
    for sv in model_description.modelVariables:
        if sv.name == "time" or sv.name not in wanted:
            continue
        if sv.shape:
            raise ValueError(f"{sv.name}: array variables are recorded by fmpy, not here")
        t = "Integer" if sv.type == "Enumeration" else sv.type
        if t not in by_type:
            raise ValueError(f"{sv.name}: {t} variables are recorded by fmpy, not here")
        by_type[t][0].append(sv.name)
        by_type[t][1].append(sv.valueReference)
    return by_type


def _initialize(fmu, md, start_time, stop_time, relative_tolerance, start_values):
    # fmpy's FMI 2.0 branch of simulateCS, call for call
    from fmpy.simulation import (apply_start_values, settable_in_initialization_mode,
                                 settable_in_instantiated)
    fmu.setupExperiment(tolerance=relative_tolerance, startTime=start_time,
                        stopTime=stop_time)
    rest = apply_start_values(fmu, md, start_values, settable=settable_in_instantiated)
    fmu.enterInitializationMode()
    apply_start_values(fmu, md, rest, settable=settable_in_initialization_mode)
    fmu.exitInitializationMode()


def simulate_cs(fmu, model_description, *, start_time, stop_time, output_interval,
                relative_tolerance=None, start_values=None, output=(), terminate=True,
                progress=None, native=None, states=None):
    """Initialize an instantiated (or reset) fmpy ``FMU2Slave`` and run it.

    Parameters
    ----------
    fmu : fmpy.fmi2.FMU2Slave
        Instantiated, not yet initialized.
    model_description : fmpy ModelDescription
    start_time, stop_time, output_interval : float
    relative_tolerance : float, optional
    start_values : mapping, optional
        Name to value, as for ``fmpy.simulate_fmu``.
    output : sequence of str
        Variables to record (scalar Real, Integer, Boolean).
    terminate : bool
        Call ``fmi2Terminate`` at the end.
    progress : list, optional
        ``progress[0]`` is set to the last time reached (read it when the run
        fails).
    native : bool, optional
        False: the loop in Python; default: in C when it could be compiled.
    states : pyharness.fmu.StateSampler, optional
        Reads the model's states at the start and whenever it is due (the C loop
        runs in chunks between its samples), so a failure can be judged by them.

    Returns
    -------
    numpy structured array
        ``time`` and the recorded variables, fmpy's column order and types,
        one row per communication point (up to the point where the model
        terminated, if it did).

    Raises
    ------
    fmpy.fmi1.FMICallException
        A call returned error or fatal, or discard without the model
        having terminated; a failed ``fmi2DoStep`` carries the rows recorded
        before it as ``exc.recorded``.
    """
    from fmpy.fmi1 import FMICallException
    md = model_description
    start_time, stop_time = float(start_time), float(stop_time)
    _initialize(fmu, md, start_time, stop_time, relative_tolerance, dict(start_values or {}))
    variable_step = bool(md.coSimulation.canHandleVariableCommunicationStepSize)
    times = communication_points(start_time, stop_time, float(output_interval), variable_step)
    n = len(times)
    cols = _columns(md, output)

    dll = fmu.dll
    comp = fmu.component.value if isinstance(fmu.component, ctypes.c_void_p) else fmu.component
    do_step = ctypes.CFUNCTYPE(ctypes.c_int, ctypes.c_void_p, ctypes.c_double, ctypes.c_double,
                               ctypes.c_int)(("fmi2DoStep", dll))
    readers = []       # (getter, vr address, count, buffer, row stride in bytes)
    buffers = {}
    for t, npt, _ct, fname in _DTYPES:
        names, vrs = cols[t]
        if not names:
            continue
        vr = np.asarray(vrs, dtype=np.uint32)
        buf = np.empty((n, len(names)), dtype=npt)
        get = ctypes.CFUNCTYPE(ctypes.c_int, ctypes.c_void_p, ctypes.c_void_p, ctypes.c_size_t,
                               ctypes.c_void_p)((fname, dll))
        readers.append((get, vr.ctypes.data, len(names), buf.ctypes.data, buf.strides[0],
                        fname, vr))
        buffers[t] = buf

    def record(k):
        for get, vra, nv, base, stride, fname, _vr in readers:
            st = get(comp, vra, nv, base + k * stride)
            if st > _WARNING:
                raise FMICallException(fname, st)

    record(0)
    last = 0
    reached = times
    if progress is not None:
        progress[0] = start_time
    # the hot loop: one doStep and one getter call per type and output point
    run = native_loop() if native is not False else None
    st = _OK
    sample = states if states else None
    if sample is not None:
        sample.read(fmu, start_time)
    if run is not None and n > 1:
        pts = np.asarray(times, dtype=np.float64)
        nt = len(readers)
        addr = ctypes.cast(dll.fmi2DoStep, ctypes.c_void_p).value
        getters = (ctypes.c_void_p * nt)(
            *[ctypes.cast(getattr(dll, r[5]), ctypes.c_void_p).value for r in readers])
        vrs = (ctypes.c_void_p * nt)(*[r[1] for r in readers])
        nvr = (ctypes.c_size_t * nt)(*[r[2] for r in readers])
        strides = (ctypes.c_size_t * nt)(*[r[4] for r in readers])
        c_last, c_status, c_which = ctypes.c_long(0), ctypes.c_int(0), ctypes.c_int(0)
        # one call for the whole run, or one per stretch between two state samples
        chunks = 64 if sample is not None else 1
        ends = sorted({min(n - 1, max(1, round(i * (n - 1) / chunks)))
                       for i in range(1, chunks + 1)})
        a, rc = 0, 0
        for b in ends:
            bases = (ctypes.c_void_p * nt)(*[r[3] + a * r[4] for r in readers])
            rc = run(comp, addr, pts.ctypes.data + a * 8, b - a + 1, nt, getters, vrs, nvr,
                     bases, strides, ctypes.byref(c_last), ctypes.byref(c_status),
                     ctypes.byref(c_which))
            last = a + c_last.value
            if rc != 0:
                break
            if sample is not None:
                sample.read(fmu, times[b])
            a = b
        if rc == 2:
            raise FMICallException(readers[c_which.value][5], c_status.value)
        st = c_status.value
    elif len(readers) == 1:
        get, vra, nv, base, stride, fname, _vr = readers[0]
        for k in range(1, n):
            t0 = times[k - 1]
            st = do_step(comp, t0, times[k] - t0, 1)
            if st > _WARNING:
                break
            st = get(comp, vra, nv, base + k * stride)
            if st > _WARNING:
                raise FMICallException(fname, st)
            last = k
            if sample is not None and sample.due(times[k]):
                sample.read(fmu, times[k])
    else:
        for k in range(1, n):
            t0 = times[k - 1]
            st = do_step(comp, t0, times[k] - t0, 1)
            if st > _WARNING:
                break
            record(k)
            last = k
            if sample is not None and sample.due(times[k]):
                sample.read(fmu, times[k])
    if last < n - 1:
        if progress is not None:
            progress[0] = times[last]
        if st == _DISCARD and fmu.getBooleanStatus(_FMI2_TERMINATED):
            # as fmpy: one more row at the last successful time
            reached = list(times[:last + 1]) + [fmu.getRealStatus(_FMI2_LAST_SUCCESSFUL)]
            last += 1
            record(last)
        else:
            exc = FMICallException("fmi2DoStep", st)
            exc.recorded = _rows(cols, buffers, times, last + 1)   # what came before
            raise exc
    elif progress is not None:
        progress[0] = times[-1]
    if terminate:
        fmu.terminate()
    return _rows(cols, buffers, reached, last + 1)


def _rows(cols, buffers, times, m):
    """The first ``m`` recorded rows as fmpy's structured result array."""
    dtype = [("time", np.float64)]
    for t, npt, _ct, _f in _DTYPES:
        dtype += [(name, np.bool_ if t == "Boolean" else npt) for name in cols[t][0]]
    res = np.empty(m, dtype=dtype)
    res["time"] = times[:m]
    for t, *_ in _DTYPES:
        if t in buffers:
            for j, name in enumerate(cols[t][0]):
                res[name] = buffers[t][:m, j] != 0 if t == "Boolean" else buffers[t][:m, j]
    return res
