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
``failed``; ``error`` says why a run failed: refused by the runner's checks;
``simulation failed (diverged)`` (a recorded signal grew tenfold, or became
inf/NaN, before the failure: :func:`pyharness.metrics.failure_kind`) or
``simulation failed (solver gave up)`` (every signal bounded) with the time
reached; a timeout or a lost worker. Every failed run that touched its FMU
carries the tail of the FMU log, and the whole log stays in
``NAME.logs/runID.log`` beside the table: the worker writes each message
there as it comes, on every backend, so a worker killed in a hung call leaves
its log for the parent to quote (a Dask worker on another machine publishes the
log to the scheduler before it ends, and the row quotes that). Rows are appended and flushed as
runs finish; rerunning the same sweep skips every ``run_id`` already in the
table with the same scenario and parameter values, so an interrupted sweep
resumes where it stopped. A table holding rows of another design (changed
ranges, seed, size, scenario or metrics) is refused and left untouched;
``--restart`` (``restart=True``) copies it to ``NAME.csv.bak`` and starts a
new one.
"""

from __future__ import annotations

import contextlib
import csv
import math
import os
import shutil
import sys
import threading
import time as _time
import warnings
from dataclasses import dataclass
from pathlib import Path

from . import scenarios as _sc
from .errors import SweepError, SweepWarning
from .sweep_design import (BACKENDS, BASE_COLUMNS, DEFAULT_SWEEP_DIR,  # noqa: F401
                           DEFAULT_TIMEOUT, SIGNAL_STATS, TRACKING_KEYS, ParameterRange,
                           SweepSpec, _default_metrics, _is_number, _metric_problems,
                           load_sweep, parse_range, parse_space, unit_design)
from .sweep_table import SweepResult, _fmt, _write_rows_atomic, read_table  # noqa: F401
from .sweep_worker import (_init_process_worker, _one_line, peak_memory_kb,  # noqa: F401
                           worker_clear_cache, worker_run, worker_stats)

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


def _backup_path(path):
    """``NAME.csv.bak``, or ``NAME.csv.<UTC time>.bak`` when that exists already."""
    bak = path.with_name(path.name + ".bak")
    if bak.exists():
        stamp = _time.strftime("%Y%m%dT%H%M%S", _time.gmtime())
        bak = path.with_name(f"{path.name}.{stamp}.bak")
    return bak


def _resume(path, plan, retry_failed, restart=False):
    """Rows already done, and whether the table must be rewritten first.

    A table with rows of another design (changed ranges, seed, size or
    scenario) is refused unless ``restart``; then it is copied to a backup
    and the sweep starts a new table.
    """
    if not path.is_file() or path.stat().st_size == 0:
        return {}, True
    raw = path.read_text()
    columns, rows = read_table(path)
    if restart:
        if rows:
            bak = _backup_path(path)
            shutil.copy2(path, bak)
            warnings.warn(f"{path}: --restart: the {len(rows)} earlier row(s) are kept in "
                          f"{bak}; the table starts anew", SweepWarning, stacklevel=3)
        return {}, True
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
    if stale or (rows and columns != plan.columns):
        what = (f"{stale} of its {len(rows)} row(s) belong" if stale
                else "its columns belong")
        raise SweepError(f"{path}: {what} to another design (changed ranges, seed, size, "
                         f"scenario or metrics); nothing was touched. Run again with "
                         f"--restart (restart=True) to start a new table, the old one "
                         f"kept as {_backup_path(path).name}, or give another --out")
    rewrite = (columns != plan.columns or len(done) != len(rows)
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


def _failed_row(task, error, wall, remote_log=None):
    """The row of a failed run, with the tail of its FMU log: from the log file when this
    process can read it, else from ``remote_log`` (the lines a Dask worker on another
    machine published before it ended, :func:`_end_hung_worker`)."""
    from .sweep_worker import with_log
    if task.get("log_path") and Path(task["log_path"]).is_file():
        error = with_log(error, task["log_path"])
    elif remote_log:
        error += (f"; FMU log (on the worker, {task['log_path']}): "
                  + " | ".join(remote_log[-3:]))
    elif task.get("log_path"):
        error += "; FMU log: (none written before the worker was lost)"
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


LOG_TOPIC = "pyharness-sweep-log"
"""Dask event topic on which a worker ending a hung run publishes that run's FMU log."""


def _end_hung_worker(task, worker=None, exit=os._exit, grace=1.0):
    """Watchdog of a Dask run past its timeout: publish the run's FMU log so far to the
    scheduler (the client reads it even when the worker's files are on another machine),
    give the message ``grace`` seconds to leave, then end the process (a hung FMU call
    cannot be interrupted; the worker's nanny starts a fresh one)."""
    try:
        if worker is None:
            from distributed import get_worker
            worker = get_worker()
        path = task.get("log_path")
        lines = []
        if path and Path(path).is_file():
            lines = [x for x in Path(path).read_text(encoding="utf-8", errors="replace")
                     .splitlines() if x][-50:]
        worker.log_event(LOG_TOPIC, {"run_id": task["run_id"], "lines": lines})
        _time.sleep(grace)
    except Exception:  # nothing must keep the watchdog from ending the hung process
        pass
    exit(75)


def _published_log(client, run_id):
    """The FMU log lines a Dask worker published for ``run_id`` before it ended, or None."""
    try:
        events = client.get_events(LOG_TOPIC)
    except Exception:  # an older scheduler without events, or a closed client
        return None
    for _stamp, msg in reversed(list(events or [])):
        if isinstance(msg, dict) and msg.get("run_id") == run_id:
            return list(msg.get("lines") or [])
    return None


def _dask_task(task, timeout):
    """Dask task: :func:`worker_run` under a watchdog that ends a hung worker."""
    timer = None
    if timeout is not None:
        timer = threading.Timer(timeout, _end_hung_worker, args=(task,))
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
                task = futures[f]
                yield (_failed_row(task, f"worker died during this run (timeout "
                                         f"after {timeout} s or a crash): "
                                         f"{type(exc).__name__}: {exc}",
                                   _time.monotonic() - started,
                                   remote_log=_published_log(client, task["run_id"])),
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
              timeout=DEFAULT_TIMEOUT, restart=False):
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
    restart : bool
        Start a new table when ``out`` holds rows of another design (the
        old table is copied to ``NAME.csv.bak`` first); without it such a
        table is refused and left untouched.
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
        Bad space, backend, metric, unknown parameter name, a fixed value
        the runner refuses, or a table of another design without
        ``restart``; raised before any run.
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

    done, rewrite = _resume(path, plan, retry_failed, restart)
    if rewrite:
        _write_rows_atomic(path, plan.columns, sorted(done.values(),
                                                      key=lambda r: r["run_id"]))
    n_before = len(done)
    pending = [t for t in plan.tasks if t["run_id"] not in done]
    if max_runs is not None:
        pending = pending[:max(0, int(max_runs))]
    log_dir = path.parent / f"{path.stem}.logs"
    for t in pending:
        # the FMU log of a failed run stays here (every backend; read back by the
        # parent when a timeout or a crash took the worker with it)
        t["log_path"] = str(log_dir / f"run{t['run_id']}.log")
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
        with contextlib.suppress(OSError):
            log_dir.rmdir()  # only when empty: no run failed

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
                   retry_failed=False, parquet=False, callback=None, timeout=None,
                   restart=False):
    """Run the sweep of a sweep file.

    Parameters
    ----------
    path : path-like
        The ``.toml`` file (or its name in ``sweeps/``).
    backend, workers, out, client, fmu_dir, scenario_dir, progress, max_runs,
    retry_failed, parquet, callback, timeout, restart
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
                     timeout=spec.timeout if timeout is None else timeout,
                     restart=restart)
