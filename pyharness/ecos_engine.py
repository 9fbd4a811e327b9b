"""Run a co-simulation configuration on ecos, an FMI co-simulation engine written in C++.

ecos (PyPI ``ecospy``, github.com/Ecos-platform/ecos) steps every FMU with one fixed
communication step and copies each connected output to its input after every step: the
Jacobi order of :mod:`pyharness.cosim`. With ``processes=True`` every FMU runs in a process
of its own (ecos's ``proxyfmu``), as a crash-isolated or remote model would.

:func:`run_ecos` takes the same configuration, overrides and checks as
:func:`pyharness.cosim.run_cosim` (:func:`~pyharness.cosim.plan_run`) and returns the same
:class:`~pyharness.runner.Result` (same columns, same metadata keys; ``master.engine`` is
``"ecos"``). What ecos does not do, the project's master keeps: the Gauss-Seidel order, the
initialization sweeps between FMUs in initialization mode, the convergence study.

ecos calls ``fmi2SetupExperiment`` without a stop time, while the project's master passes
the run's: an FMU whose solver shortens its last internal step to land on the stop time then
gives values at the last communication point that differ at the level of its tolerance
(measured on ``arm_pd`` stopped at 0.5 s, in the middle of a move: 3e-7 N.m on tau1, 4e-8 of
its range); elsewhere the two engines agree to round-off.

Two things of the ``ecospy`` wheel are handled here: its ``libecosc.so`` needs
``libtbb.so.12``, which the ``tbb`` wheel installs in the environment's ``lib/`` (loaded
before ``ecospy``), and its ``ecos``/``proxyfmu`` executables ship without the execute bit
(set when the files are ours to change, else a clear error).
"""

from __future__ import annotations

import contextlib
import ctypes
import os
import shutil
import sys
import tempfile
import time as _time
from pathlib import Path

import numpy as np

from . import scenarios as _sc
from .cosim import plan_run, run_metadata
from .cosim_config import CosimConfig, load_config
from .errors import CosimConfigError, CosimStepError, EcosUnavailableError
from .results import Result, check_formats, write_results

__all__ = ["EcosUnavailableError", "run_ecos", "simulate_on_ecos", "load_ecospy"]


_ECOSPY = None


def load_ecospy():
    """Import ``ecospy`` with its runtime in place; the module.

    Raises
    ------
    EcosUnavailableError
        ``ecospy`` or ``libtbb.so.12`` not installed, or the wheel's executables cannot be
        made executable.
    """
    global _ECOSPY
    if _ECOSPY is not None:
        return _ECOSPY
    if sys.platform.startswith("linux"):
        for lib in (Path(sys.prefix) / "lib" / "libtbb.so.12",
                    Path(sys.base_prefix) / "lib" / "libtbb.so.12"):
            if lib.is_file():
                ctypes.CDLL(str(lib), mode=ctypes.RTLD_GLOBAL)
                break
    try:
        import ecospy
    except (ImportError, OSError) as exc:
        raise EcosUnavailableError(
            f"the ecos engine needs the packages ecospy and tbb of requirements.txt "
            f"({exc})") from None
    bins = Path(ecospy.__file__).parent / "binaries"
    for name in ("ecos", "proxyfmu"):
        exe = bins / name
        if exe.is_file() and not os.access(exe, os.X_OK):
            try:
                exe.chmod(exe.stat().st_mode | 0o111)
            except OSError as exc:
                raise EcosUnavailableError(f"{exe} is not executable and cannot be made so "
                                           f"({exc}); run chmod +x on it") from None
    ecospy.EcosLib.set_log_level("warn")  # its info lines would flood the console
    _ECOSPY = ecospy
    return ecospy


@contextlib.contextmanager
def _proxy_workdir(active, logs):
    """ecos's proxyfmu child processes write ``logs/<instance>.txt`` into the current
    folder: run them in a temporary one and keep what they wrote as the run's FMU log
    (``logs``: instance name -> last 50 lines). Changes the process's working folder
    while it runs."""
    if not active:
        yield
        return
    old = os.getcwd()
    tmp = tempfile.mkdtemp(prefix="ecos_proxy_")
    os.chdir(tmp)
    try:
        yield
    finally:
        os.chdir(old)
        for f in sorted(Path(tmp, "logs").glob("*.txt")):
            logs[f.stem] = f.read_text(errors="replace").splitlines()[-50:]
        shutil.rmtree(tmp, ignore_errors=True)


def _getter(sim, fmi_type):
    """ecos's read function for a variable of FMI type ``fmi_type`` (Real by default)."""
    return {"Integer": sim.get_integer, "Enumeration": sim.get_integer,
            "Boolean": sim.get_bool}.get(fmi_type, sim.get_real)


def _last_error(ecospy):
    try:
        return ecospy.EcosLib.get_last_error()
    except Exception:  # the library's own error reporting failed: say nothing more
        return ""


class _EcosFailure(Exception):
    """ecos failed ``where`` ("loading the system" or "stepping") at time ``t``."""

    def __init__(self, where, t, message):
        super().__init__(message)
        self.where, self.t = where, t


def _simulate(ecospy, models, *, step, start_time, n_steps, every, reads, connections=(),
              parameters=None, processes=False):
    """Build one ecos system, initialize it and take ``n_steps`` communication steps.

    ``models``: instance name -> FMU path; ``connections``: (source id, destination id) of
    Real variables (ids ``"instance::variable"``); ``parameters``: id -> value, set before
    initialization; ``reads``: (id, FMI type) recorded at the start and after every
    ``every``-th step. Returns the communication times ecos reports (it accumulates
    ``t += step``) and the values, one row per record.

    Raises
    ------
    _EcosFailure
        With the engine's last error; the system is freed either way.
    """
    ss = ecospy.EcosSimulationStructure()
    sim = None
    t = start_time
    where = "loading the system"
    try:
        for name, path in models.items():
            uri = str(Path(path).resolve())
            ss.add_model(name, f"proxyfmu://localhost?file={uri}" if processes else uri)
        for src, dst in connections:
            ss.make_real_connection(src, dst)
        if parameters:
            ss.add_parameter_set("config", dict(parameters))
        sim = ecospy.EcosSimulation(structure=ss, step_size=step)
        sim.init(start_time=start_time, parameter_set="config" if parameters else None)
        where = "stepping"
        read = [(i, _getter(sim, fmi_type)) for i, fmi_type in reads]
        n_rec = n_steps // every + 1
        ts = np.empty(n_rec)
        ys = np.empty((n_rec, len(read)))
        ts[0] = t = sim.get_time()
        ys[0] = [g(i) for i, g in read]
        k_rec = 1
        for k in range(n_steps):
            t = sim.step(1)
            if (k + 1) % every == 0:
                ts[k_rec] = t
                ys[k_rec] = [g(i) for i, g in read]
                k_rec += 1
        sim.terminate()
    except Exception as exc:  # ecospy raises plain Exception with the engine's last error
        raise _EcosFailure(where, t, f"{exc} {_last_error(ecospy)}".strip()) from exc
    finally:
        if sim is not None:
            sim.free()
        ss.free()
    return ts, ys


def run_ecos(config, *, step=None, stop_time=None, processes=False, out_dir=None,
             write=False, fmu_dir=None, cosim_dir=None, scenario_dir=None, overrides=None,
             name=None, formats=("csv",)):
    """Run a co-simulation on ecos.

    Parameters
    ----------
    config : CosimConfig or str or path-like
        As in :func:`pyharness.cosim.run_cosim`.
    step, stop_time : float, optional
        Override the configuration's communication step and end time [s].
    processes : bool
        Run every FMU in a process of its own (ecos's proxyfmu).
    out_dir, write, fmu_dir, cosim_dir, scenario_dir, overrides, name, formats
        As in :func:`pyharness.cosim.run_cosim`.

    Returns
    -------
    Result
        The recorded communication points and signals; ``metadata["master"]`` has
        ``engine = "ecos"``, ``method = "jacobi"`` and ``processes``.

    Raises
    ------
    CosimConfigError
        As :func:`pyharness.cosim.run_cosim` (before any FMU is loaded).
    CosimStepError
        ecos failed to load, initialize or step the system.
    EcosUnavailableError
        ecospy is not installed.
    """
    if not isinstance(config, CosimConfig):
        config = load_config(config, cosim_dir=cosim_dir, fmu_dir=fmu_dir)
    cfg = config
    if write:  # an unknown format is refused before the run, not after it
        formats = check_formats(formats)
    plan = plan_run(cfg, step=step, method="jacobi", stop_time=stop_time,
                    scenario_dir=scenario_dir, overrides=overrides)
    if plan.n_total != plan.n_steps:
        raise CosimConfigError(f"stop_time {plan.stop_time:g} s is not a multiple of the "
                               f"step {plan.step:g} s; ecos steps with one fixed step only",
                               source=cfg.name)
    ecospy = load_ecospy()
    params = {}
    for fname, vals in plan.values.items():
        for k, v in vals.items():
            var = plan.infos[fname].variables[k]
            params[f"{fname}::{k}"] = (bool(v) if var.type == "Boolean" else
                                      int(v) if var.type in ("Integer", "Enumeration")
                                      else float(v))
    logs = {}
    t0 = _time.perf_counter()
    with _proxy_workdir(processes, logs):
        try:
            t_ecos, data = _simulate(
                ecospy, {fname: spec.path for fname, spec in cfg.fmus.items()},
                connections=[(f"{s}::{sv.name}", f"{d}::{dv.name}")
                             for s, sv, d, dv in plan.resolved],
                parameters=params, step=plan.step, start_time=cfg.start_time,
                n_steps=plan.n_total, every=plan.record_every,
                reads=[(f"{fname}::{var.name}", var.type) for _c, fname, var in plan.signals],
                processes=processes)
        except _EcosFailure as exc:
            raise CosimStepError(cfg.name, "ecos", exc.t, plan.stop_time,
                                 f"{exc.where}: {exc}", []) from exc
    t = float(t_ecos[-1])
    k_rec = len(t_ecos)
    # the records at the exact grid (ecos's own times drift by round-off, see above)
    t_rec = cfg.start_time + plan.step * plan.record_every * np.arange(k_rec)
    wall = _time.perf_counter() - t0
    signals = {col: data[:, j].copy() for j, (col, _, _) in enumerate(plan.signals)}
    meta = run_metadata(cfg, plan, {"engine": "ecos", "method": "jacobi",
                                    "processes": bool(processes),
                                    "ecos_version": repr(ecospy.EcosLib.version()),
                                    "engine_time_s": float(t)},
                        n_samples=k_rec, wall=wall, logs=logs, name=name)
    result = Result(name or cfg.name, t_rec, signals, meta)
    if write:
        write_results(result, out_dir or _sc.REPO_ROOT / "results", formats)
    return result


def simulate_on_ecos(fmu, *, stop_time, step, names, parameters=None, start_time=0.0,
                     processes=False):
    """One FMU alone on ecos (no connections), sampled after every communication step.

    Parameters
    ----------
    fmu : path-like
        A Co-Simulation FMU.
    stop_time, step : float
        [s]; ``stop_time - start_time`` must be a whole number of steps.
    names : sequence of str
        Variables to record (Real, Integer or Boolean).
    parameters : mapping, optional
        Name -> value, set by ecos before initialization.
    start_time : float
    processes : bool
        Run the FMU in a process of its own.

    Returns
    -------
    t : numpy.ndarray
        The communication points as ecos reports them (ecos accumulates ``t += step``).
    values : numpy.ndarray
        ``[len(t), len(names)]``.

    Raises
    ------
    ValueError
        The time span is not a whole number of steps.
    CosimStepError
        ecos failed.
    """
    n = (stop_time - start_time) / step
    if abs(n - round(n)) > 1e-9 * max(1.0, n):
        raise ValueError(f"{stop_time - start_time:g} s is not a whole number of steps of "
                         f"{step:g} s")
    n = int(round(n))
    ecospy = load_ecospy()
    import fmpy
    md = fmpy.read_model_description(str(fmu))
    types = {v.name: v.type for v in md.modelVariables}
    try:
        ts, ys = _simulate(ecospy, {"m": fmu}, step=step, start_time=start_time, n_steps=n,
                           every=1, reads=[(f"m::{k}", types.get(k)) for k in names],
                           parameters={f"m::{k}": v for k, v in (parameters or {}).items()},
                           processes=processes)
    except _EcosFailure as exc:
        raise CosimStepError(Path(fmu).stem, "ecos", exc.t, stop_time, str(exc), []) from exc
    return ts, ys
