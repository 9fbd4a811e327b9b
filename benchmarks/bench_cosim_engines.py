"""Co-simulation engines side by side: the project's master, ecos in process, ecos with one
process per FMU, and the SSP export, on the same systems and step, measured in one run.

Usage::

    python benchmarks/bench_cosim_engines.py [--repeat 3] [--stop-time 10]

For each configuration of ``cosim/`` prints the best wall time of ``--repeat`` runs of

- ``builtin gs``: :func:`pyharness.cosim.run_cosim`, Gauss-Seidel (the configuration's order);
- ``builtin jacobi``: the same master in Jacobi order (what ecos does);
- ``ecos``: :func:`pyharness.ecos_engine.run_ecos`, in process;
- ``ecos proxy``: the same with every FMU in a process of its own (proxyfmu);
- ``ssp export``: :func:`pyharness.ssp.write_ssp` (validation and fmpy's read-back included);

and each one's ratio to ``builtin jacobi``, plus the largest difference between ecos and the
builtin Jacobi run (relative to each signal's range). It is a script, not a timed test.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from pyharness.cosim import run_cosim  # noqa: E402
from pyharness.ecos_engine import run_ecos  # noqa: E402
from pyharness.ssp import write_ssp  # noqa: E402


def best(fn, repeat):
    out, times = None, []
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return min(times), out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--stop-time", type=float, default=10.0)
    ap.add_argument("--configs", nargs="*", default=["arm_pd", "arm_ctc_refaccel"])
    args = ap.parse_args(argv)
    tmp = Path(tempfile.mkdtemp(prefix="bench_cosim_"))
    print(f"stop time {args.stop_time:g} s, best of {args.repeat}; ratio = time / builtin "
          f"jacobi")
    for cfg in args.configs:
        rows = {}
        rows["builtin gs"] = best(lambda: run_cosim(cfg, stop_time=args.stop_time),
                                  args.repeat)
        rows["builtin jacobi"] = best(lambda: run_cosim(cfg, method="jacobi",
                                                        stop_time=args.stop_time),
                                      args.repeat)
        rows["ecos"] = best(lambda: run_ecos(cfg, stop_time=args.stop_time), args.repeat)
        rows["ecos proxy"] = best(lambda: run_ecos(cfg, stop_time=args.stop_time,
                                                   processes=True), args.repeat)
        rows["ssp export"] = best(lambda: write_ssp(cfg, tmp / f"{cfg}.ssp"), args.repeat)
        ref_t = rows["builtin jacobi"][0]
        jac = rows["builtin jacobi"][1]
        h = jac.metadata["master"]["step"]
        print(f"\n{cfg} (step {h:g} s, {jac.metadata['master']['n_steps']} steps)")
        print(f"  {'engine':16s} {'wall [s]':>9s} {'ratio':>7s}  max |diff| / range vs jacobi")
        for name, (t, r) in rows.items():
            diff = ""
            if name.startswith("ecos"):
                d = max(float(np.max(np.abs(r[k] - jac[k])) / max(np.ptp(jac[k]), 1e-12))
                        for k in jac.signals)
                diff = f"{d:.1e}"
            print(f"  {name:16s} {t:9.3f} {t / ref_t:7.2f}  {diff}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
