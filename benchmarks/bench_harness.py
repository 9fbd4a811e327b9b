"""Benchmark of the harness: sweep throughput, per-run overhead, simulation speed, memory.

Usage::

    python benchmarks/bench_harness.py [--runs 16] [--memory-runs 1000]

Prints, measured in one run on this machine:

1. runs per second of the same LHS sweep (the full 10 s ``arm_ctc_ffc``
   scenario) on 1 and 2 local processes and on a Dask ``LocalCluster`` with
   2 single-threaded worker processes, including worker start-up;
2. the per-run overhead of the harness above the bare FMU calls: the same
   FMU, settings and recorded signals run (a) by fmpy directly on one
   instance reset between runs and (b) through the sweep worker
   (``pyharness.sweep.worker_run``: runner checks, result, metrics);
3. the speed of the whole thesis scenario (``arm_ctc_ffc``, 10 s) as
   simulated seconds per wall second, Co-Simulation and Model Exchange;
4. a worker's peak memory (``VmHWM``) after 100 and after N runs in one
   fresh process, for the sweep worker (one instance, reset between runs)
   and, for contrast, for plain ``fmpy.simulate_fmu`` calls that each load
   the FMU again.

It is a script, not a timed test: the figures depend on the machine.
"""

from __future__ import annotations

import argparse
import dataclasses
import multiprocessing as mp
import re
import shutil
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from pyharness import scenarios as sc  # noqa: E402
from pyharness import sweep  # noqa: E402

SPACE = {p: "±30%" for p in ("plant_m1", "plant_m2", "plant_a2", "plant_R", "plant_K")}
FMU = REPO / "fmus" / "ArmTracking_Scenarios_ArmCTCFFC.fmu"


def _scenario_dir(tmp):
    d = Path(tmp) / "scenarios"
    d.mkdir()
    shutil.copy(sc.DEFAULT_SCENARIO_DIR / "parameter_sets.toml", d)
    src = (sc.DEFAULT_SCENARIO_DIR / "arm_ctc_ffc.toml").read_text()
    for name, stop in (("full", 10.0), ("short", 2.6), ("tiny", 0.2)):
        text = re.sub(r"(?m)^stop_time\s*=.*$", f"stop_time = {stop}", src)
        (d / f"{name}.toml").write_text(text)
    return d


def _throughput(sdir, tmp, runs):
    from dask.distributed import Client, LocalCluster
    out = {}
    for label, kw in (("1 process", dict(backend="processes", workers=1)),
                      ("2 processes", dict(backend="processes", workers=2))):
        r = sweep.run_sweep("full", SPACE, n=runs, seed=1, scenario_dir=sdir,
                            out=Path(tmp) / f"tp_{kw['workers']}.csv", progress=False, **kw)
        out[label] = (r.n_ok, r.wall_time, _mean_run(r))
    t0 = time.perf_counter()
    with LocalCluster(n_workers=2, processes=True, threads_per_worker=1,
                      dashboard_address=None, silence_logs=40) as cluster, \
            Client(cluster) as client:
        t_up = time.perf_counter() - t0
        r = sweep.run_sweep("full", SPACE, n=runs, seed=1, scenario_dir=sdir,
                            out=Path(tmp) / "tp_dask.csv", progress=False,
                            backend="dask", client=client)
    out["Dask LocalCluster (2 workers)"] = (r.n_ok, r.wall_time + t_up, _mean_run(r))
    return out


def _mean_run(r):
    # mean wall time of one successful run inside its worker: start-up and
    # contention for the CPUs show as the difference to the sweep's wall time
    x = [row["wall_time"] for row in r.rows if row["status"] == "ok"]
    return sum(x) / len(x) if x else float("nan")


def _bare_vs_worker(sdir, runs):
    """Per-run wall time of bare fmpy (instance reused) and of the sweep worker."""
    import fmpy
    from fmpy.simulation import instantiate_fmu
    from pyharness.fmu import coerce_value as _coerce, read_fmu

    scen = sc.load_scenario("short", sdir, known_fmus=None)
    sets = sc.load_parameter_sets(sdir)
    values, _ = sc.resolve_parameters(scen, sets)
    info = read_fmu(FMU)
    md = info.model_description
    start = {k: _coerce(info.variables[k], v) for k, v in values.items()}
    calculated = [n for n, v in info.variables.items()
                  if v.causality == "calculatedParameter" and v.type == "Real"]
    outputs = list(scen.signals) + calculated
    unzip = fmpy.extract(str(FMU))
    fmu = instantiate_fmu(unzip, md, fmi_type="CoSimulation")
    kw = dict(validate=False, start_time=0.0, stop_time=scen.stop_time,
              relative_tolerance=scen.relative_tolerance,
              output_interval=scen.output_interval, fmi_type="CoSimulation",
              model_description=md, fmu_instance=fmu, output=outputs)
    fmpy.simulate_fmu(unzip, start_values=start, **kw)  # warm caches
    t0 = time.perf_counter()
    for _ in range(runs):
        fmu.reset()
        fmpy.simulate_fmu(unzip, start_values=start, **kw)
    bare = (time.perf_counter() - t0) / runs
    fmu.freeInstance()
    shutil.rmtree(unzip, ignore_errors=True)

    task = {"run_id": 0, "sample": 0, "scenario": "short",
            "scenario_path": str(sdir / "short.toml"), "scenario_dir": str(sdir),
            "fmu_dir": str(FMU.parent), "extra_sets": [], "values": {}, "params": [],
            "metrics": sweep._default_metrics(scen)}
    sweep.worker_run(task)  # opens the instance
    t0 = time.perf_counter()
    for _ in range(runs):
        row, _ = sweep.worker_run(task)
        assert row["status"] == "ok", row["error"]
    harness = (time.perf_counter() - t0) / runs
    sweep.worker_clear_cache()
    return bare, harness, scen.stop_time


def _speed(sdir):
    from pyharness.runner import run_scenario
    scen = sc.load_scenario("full", sdir, known_fmus=None)
    out = {}
    for iface in ("cs", "me"):
        s = dataclasses.replace(scen, interface=iface)
        run_scenario(s, scenario_dir=sdir, write=False)  # first call loads the library
        t0 = time.perf_counter()
        r = run_scenario(s, scenario_dir=sdir, write=False)
        out[iface] = (scen.stop_time, time.perf_counter() - t0, len(r.time))
    return out


def _memory_worker(sdir, n_runs, mode, q):
    """In a fresh process: run n_runs, report VmHWM after 100 and after n_runs."""
    import fmpy
    marks = {}
    if mode == "sweep worker":
        scen = sc.load_scenario("tiny", sdir, known_fmus=None)
        base = {"scenario": "tiny", "scenario_path": str(sdir / "tiny.toml"),
                "scenario_dir": str(sdir), "fmu_dir": str(FMU.parent), "extra_sets": [],
                "params": ["plant_m1"], "metrics": sweep._default_metrics(scen)}
        for i in range(n_runs):
            row, _ = sweep.worker_run({**base, "run_id": i, "sample": i,
                                       "values": {"plant_m1": 1.5 + 1e-3 * (i % 500)}})
            if row["status"] != "ok":
                raise RuntimeError(row["error"])
            if i + 1 in (1, 100, n_runs):
                marks[i + 1] = sweep.peak_memory_kb()["vmhwm_kb"]
        inst = sweep.worker_stats()["instances"]
        marks["instances"] = [(i["runs"], i["created"]) for i in inst]
    else:
        for i in range(n_runs):
            fmpy.simulate_fmu(str(FMU), validate=False, stop_time=0.2,
                              relative_tolerance=1e-6, output_interval=1e-3,
                              start_values={"plant_m1": 1.5 + 1e-3 * (i % 500)},
                              output=["qm1", "qm2"])
            if i + 1 in (1, 100, n_runs):
                marks[i + 1] = sweep.peak_memory_kb()["vmhwm_kb"]
    q.put(marks)


def _memory(sdir, n_runs, mode):
    ctx = mp.get_context("spawn")
    q = ctx.Queue()
    p = ctx.Process(target=_memory_worker, args=(sdir, n_runs, mode, q))
    t0 = time.perf_counter()
    p.start()
    marks = q.get()
    p.join()
    return marks, time.perf_counter() - t0


def main(argv=None):
    """Run every measurement and print the figures.

    Parameters
    ----------
    argv : list of str, optional

    Returns
    -------
    int
    """
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--runs", type=int, default=24, help="runs per throughput sweep")
    ap.add_argument("--overhead-runs", type=int, default=40)
    ap.add_argument("--memory-runs", type=int, default=1000)
    args = ap.parse_args(argv)
    if not FMU.is_file():
        print(f"{FMU} not built: run `make fmus` first", file=sys.stderr)
        return 1
    with tempfile.TemporaryDirectory() as tmp:
        sdir = _scenario_dir(tmp)
        print(f"FMU {FMU.name}; {mp.cpu_count()} CPUs; Python {sys.version.split()[0]}\n")

        print(f"1. Sweep throughput: {args.runs} LHS runs of arm_ctc_ffc (10 s simulated, "
              f"CS), wall time incl. worker start-up")
        tp = _throughput(sdir, tmp, args.runs)
        base = tp["1 process"][0] / tp["1 process"][1]
        for label, (ok, wall, per_run) in tp.items():
            rate = ok / wall
            print(f"   {label:32s} {ok:3d} ok in {wall:6.2f} s  {rate:6.2f} runs/s  "
                  f"x{rate / base:.2f} vs 1 process  (mean run in its worker "
                  f"{per_run:.3f} s)")

        print(f"\n2. Harness overhead per run ({args.overhead_runs} runs of arm_ctc_ffc cut "
              f"to 2.6 s, same FMU instance, settings and signals)")
        bare, harness, stop = _bare_vs_worker(sdir, args.overhead_runs)
        print(f"   bare fmpy (reset + simulate_fmu)   {bare * 1e3:8.2f} ms/run")
        print(f"   sweep worker (runner + metrics)    {harness * 1e3:8.2f} ms/run")
        print(f"   overhead                           {(harness - bare) * 1e3:8.2f} ms/run "
              f"= {100 * (harness - bare) / bare:.1f} % of the bare run "
              f"(ratio {harness / bare:.3f})")

        print("\n3. Whole thesis scenario arm_ctc_ffc (10 s, output every 1 ms) through the "
              "runner")
        sp = _speed(sdir)
        for iface, (sim, wall, n) in sp.items():
            label = "Co-Simulation (FMU's solver)" if iface == "cs" else "Model Exchange (CVode)"
            print(f"   {label:30s} {wall:6.3f} s wall  {sim / wall:7.1f} simulated s per "
                  f"wall s  ({n} samples)")
        print(f"   ratio CS / ME speed: {(sp['cs'][0] / sp['cs'][1]) / (sp['me'][0] / sp['me'][1]):.2f}")

        n = args.memory_runs
        print(f"\n4. Peak memory (VmHWM) of one fresh worker process, arm_ctc_ffc cut to "
              f"0.2 s, {n} runs")
        for mode in ("sweep worker", "plain simulate_fmu"):
            marks, wall = _memory(sdir, n, mode)
            growth = marks[n] - marks[100]
            extra = ""
            if "instances" in marks:
                extra = f"; instance (runs, created) = {marks['instances']}"
            print(f"   {mode:20s} after 1: {marks[1] / 1024:7.1f} MiB, after 100: "
                  f"{marks[100] / 1024:7.1f} MiB, after {n}: {marks[n] / 1024:7.1f} MiB; "
                  f"growth 100->{n}: {growth / 1024:+.1f} MiB "
                  f"(ratio {marks[n] / marks[100]:.3f}); {wall:.1f} s{extra}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
