"""The worker side of a sweep: one run in this process on a cached FMU instance.

Each worker process extracts an FMU once, instantiates it once, and resets
it between runs (``fmi2Reset``); the instances are cached per thread, keyed
by FMU path and hash (see :mod:`pyharness.sweep`).

Part of :mod:`pyharness.sweep` (which re-exports its public names).
"""

from __future__ import annotations

import itertools
import os
import sys
import threading
import time as _time
from pathlib import Path

from . import scenarios as _sc
from .sweep_design import _ERROR_CHARS, _compute_metrics

__all__ = ["worker_run", "worker_stats", "worker_clear_cache", "peak_memory_kb"]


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
    tee = None
    cause = ""
    log_path = task.get("log_path")
    try:
        scen, sets, info = _prepared(task)
        inst = _instance_for(scen, info)
        inst.ready()
        serial = inst.serial
        if log_path:
            # every FMU message also goes to a file as it comes: a worker killed in a
            # hung call (timeout) leaves its log for the parent to report
            Path(log_path).parent.mkdir(parents=True, exist_ok=True)
            tee = inst.inst.log.tee = open(log_path, "w", encoding="utf-8")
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
        what = {"diverged": "diverged", "solver": "solver gave up"}.get(exc.kind, exc.kind)
        row["status"] = "failed"
        row["error"] = (f"simulation failed ({what}) at t = {exc.time_reached:.6g} s of "
                        f"'{exc.scenario}': {exc.detail}")
        cause = exc.cause
        if not log_path:  # no log file: the log travels in the message
            cause += "; FMU log: " + (" | ".join(exc.log[-3:]) or "(no messages)")
    except Exception as exc:  # any other failure of one run must not end the sweep
        if inst is not None:
            inst.dirty = True
        row["status"], row["error"] = "failed", _one_line(f"{type(exc).__name__}: {exc}")
    finally:
        if tee is not None:
            inst.inst.log.tee = None
            tee.close()
    if log_path and Path(log_path).is_file():
        if row["status"] == "ok":
            Path(log_path).unlink()
        else:
            row["error"] = with_log(row["error"], log_path)
    if cause:
        row["error"] += f"; {cause}"
    row["error"] = _one_line(row["error"])
    row["wall_time"] = _time.perf_counter() - t0
    return row, {"pid": os.getpid(), "instance": serial}


def with_log(error, log_path, tail=3):
    """A failed run's error followed by the tail of its FMU log and where the whole log is.

    Parameters
    ----------
    error : str
        What failed (one line, without the solver's own message).
    log_path : path-like
        The file the FMU's messages were written to while the run went on.
    tail : int
        Last messages quoted.

    Returns
    -------
    str
    """
    p = Path(log_path)
    try:
        lines = [x for x in p.read_text(encoding="utf-8", errors="replace").splitlines() if x]
    except OSError:
        lines = []
    if not lines:
        p.unlink(missing_ok=True)
        return f"{error}; FMU log: (no messages)"
    return f"{error}; FMU log ({p}): {' | '.join(lines[-tail:])}"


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


