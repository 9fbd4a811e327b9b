"""The 10,000-run uncertainty sweep of the FEL scenario: its rate on each backend, and how the
cost of one run grows with the simulated time and the output grid. A script, not a timed test.

    python benchmarks/bench_sweep.py [--runs 24] [--no-cluster]

1. Runs per second per core of the first ``--runs`` rows of ``sweeps/fel_table31_10k.toml``
   (into a temporary table, so nothing of a real sweep is touched), measured one after the
   other in this run, on
   - the processes backend with 1 and with 2 worker processes;
   - a Dask cluster made of processes started separately, as a user would start them on
     other machines: ``dask scheduler`` and ``dask worker ADDRESS --nworkers 2``, the
     address given to the sweep (``pyharness sweep FILE --scheduler ADDRESS``);
   each with the wall time the 10,000 runs would take at that rate. The wall time includes
   each worker's start (opening the FMU), as a user's sweep does.
2. The CPU time of one FEL run in this process (best of ``--repeat``) for 10, 100 and 1000 s
   simulated on the 1 ms grid, and for the 10, 1 and 0.1 ms grids over 10 s, each as a ratio
   to the scenario's own 10 s on 1 ms.
"""

from __future__ import annotations

import argparse
import socket
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
if str(REPO) not in sys.path:
    sys.path.insert(0, str(REPO))

SWEEP = REPO / "sweeps" / "fel_table31_10k.toml"
TOTAL = 10_000


def _rate(label, workers, runs, **kw):
    from pyharness.sweep import run_sweep_file
    with tempfile.TemporaryDirectory() as d:
        t0 = time.perf_counter()
        r = run_sweep_file(SWEEP, out=Path(d) / "bench.csv", max_runs=runs, progress=False,
                           workers=workers, **kw)
        wall = time.perf_counter() - t0
    failed = sum(row["status"] != "ok" for row in r.rows)
    per_core = runs / wall / workers
    print(f"  {label:<28} {workers:>7} {runs:>5} {wall:>8.1f} {per_core:>14.2f} "
          f"{TOTAL / (per_core * workers) / 60:>16.1f}" + (f"   ({failed} failed)" if failed else ""))
    return per_core


def _free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _cluster_rate(runs):
    """A scheduler and a worker process of 2 workers, started as separate commands."""
    from dask.distributed import Client
    dask = str(Path(sys.executable).with_name("dask"))
    port = _free_port()
    addr = f"tcp://127.0.0.1:{port}"
    log = tempfile.TemporaryFile()
    procs = [subprocess.Popen([dask, "scheduler", "--host", "127.0.0.1", "--port", str(port),
                               "--no-dashboard"], stdout=log, stderr=log)]
    try:
        time.sleep(2.0)
        procs.append(subprocess.Popen([dask, "worker", addr, "--nworkers", "2", "--nthreads",
                                       "1", "--no-dashboard"], stdout=log, stderr=log))
        with Client(addr, timeout=60) as client:
            client.wait_for_workers(2, timeout=120)
            print(f"  (dask scheduler at {addr}, one dask worker process of 2 workers)")
            return _rate("dask cluster", 2, runs, backend="dask", client=client)
    finally:
        for p in reversed(procs):
            p.terminate()
        for p in procs:
            try:
                p.wait(timeout=20)
            except subprocess.TimeoutExpired:
                p.kill()


def _one_run_costs(repeat):
    import dataclasses

    from pyharness.runner import run_scenario
    from pyharness.scenarios import load_scenario
    s = load_scenario("arm_fel")
    signals = ["qm1", "qm2", "v1", "v2"]   # what a sweep's metrics need; the same in every run

    def cpu(stop, interval=1e-3):
        sc = dataclasses.replace(s, output_interval=interval)
        best = float("inf")
        for _ in range(repeat):
            t0 = time.process_time()
            run_scenario(sc, write=False, stop_time=stop, signals=signals, max_values=10**9)
            best = min(best, time.process_time() - t0)
        return best

    base = cpu(10.0)
    print(f"\nOne arm_fel run recording {', '.join(signals)} (CPU s in this process, best of "
          f"{repeat}; ratio to 10 s on the 1 ms grid)")
    print(f"  {'simulated s':>11} {'grid':>8} {'CPU s':>8} {'ratio':>7}")
    print(f"  {10.0:>11g} {'1 ms':>8} {base:>8.3f} {1.0:>7.2f}")
    for stop in (100.0, 1000.0):
        c = cpu(stop)
        print(f"  {stop:>11g} {'1 ms':>8} {c:>8.3f} {c / base:>7.2f}")
    for interval in (1e-2, 1e-4):
        c = cpu(10.0, interval)
        print(f"  {10.0:>11g} {f'{interval * 1e3:g} ms':>8} {c:>8.3f} {c / base:>7.2f}")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--runs", type=int, default=24, help="rows of the sweep run per backend")
    ap.add_argument("--repeat", type=int, default=2, help="repeats of each single-run cost")
    ap.add_argument("--no-cluster", action="store_true", help="skip the Dask cluster")
    args = ap.parse_args(argv)
    print(f"{SWEEP.relative_to(REPO)}: the first {args.runs} of its {TOTAL} runs per backend")
    print(f"  {'backend':<28} {'workers':>7} {'runs':>5} {'wall s':>8} {'runs/s/core':>14} "
          f"{'10,000 runs, min':>16}")
    _rate("processes", 1, args.runs)
    _rate("processes", 2, args.runs)
    if not args.no_cluster:
        _cluster_rate(args.runs)
    _one_run_costs(args.repeat)
    return 0


if __name__ == "__main__":
    sys.exit(main())
