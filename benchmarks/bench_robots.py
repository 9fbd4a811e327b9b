"""Build time and simulation speed of the n-joint robots' scenario FMUs beside the 2-DOF arm's,
measured side by side in one run and printed as ratios to the arm.

Every model is exported with this checkout's exporter (``python -m pyharness build``, C compiler
and fmpy validation included) into a temporary folder, the models in turn, ``--repeat`` rounds
(best of the rounds). Each FMU is then simulated for 5 s (output every 1 ms, relative tolerance
1e-7) in Co-Simulation (the FMU's own solver) and in Model Exchange (fmpy's CVode), models
interleaved, best of ``--repeat`` runs.

    python benchmarks/bench_robots.py [--repeat N] [--only NAME ...]

``--only`` limits the run to some models (class names without the package; the arm is always
measured, as the reference of the ratios).
"""

import argparse
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
ARM = "ArmTracking.Scenarios.ArmCTCFFC"
MODELS = [ARM] + [f"ArmTracking.Manipulators.Scenarios.{m}" for m in
                  ("Puma560CTC", "ScaraCTC", "Puma560CTCFFC", "ScaraCTCFFC", "Puma560Line",
                   "ScaraLine", "Puma560OTC", "ScaraOTC", "Puma560FEL", "ScaraFEL")]


def build(model, out):
    t0 = time.perf_counter()
    proc = subprocess.run([sys.executable, "-m", "pyharness", "build",
                           str(REPO / "modelica" / "ArmTracking" / "package.mo"),
                           "--model", model, "--out", str(out)], cwd=REPO,
                          capture_output=True, text=True)
    dt = time.perf_counter() - t0
    if proc.returncode != 0:
        raise SystemExit(f"build of {model} failed:\n{proc.stdout[-2000:]}{proc.stderr[-2000:]}")
    return dt, out / (model.replace(".", "_") + ".fmu")


def simulate(fmu, fmi_type):
    import fmpy
    t0 = time.perf_counter()
    fmpy.simulate_fmu(str(fmu), fmi_type=fmi_type, stop_time=5.0, output_interval=1e-3,
                      relative_tolerance=1e-7, validate=False)
    return time.perf_counter() - t0


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=2)
    ap.add_argument("--only", nargs="+", metavar="NAME",
                    help="measure only these models (e.g. Puma560OTC ScaraFEL) beside the arm")
    args = ap.parse_args(argv)
    models = MODELS if not args.only else [ARM] + [m for m in MODELS[1:]
                                                   if m.rsplit(".", 1)[-1] in args.only]
    builds = {m: [] for m in models}
    runs = {(m, k): [] for m in models for k in ("CoSimulation", "ModelExchange")}
    with tempfile.TemporaryDirectory() as tmp:
        fmus = {}
        for r in range(args.repeat):
            for m in models:
                dt, fmus[m] = build(m, Path(tmp) / f"round{r}")
                builds[m].append(dt)
        for _ in range(args.repeat):
            for m in models:
                for k in ("CoSimulation", "ModelExchange"):
                    runs[(m, k)].append(simulate(fmus[m], k))
    b0 = min(builds[ARM])
    s0 = {k: min(runs[(ARM, k)]) for k in ("CoSimulation", "ModelExchange")}
    print(f"best of {args.repeat}; simulation 5 s of model time, output 1 ms, rtol 1e-7; "
          f"ratios to {ARM.rsplit('.', 1)[-1]}")
    print(f"{'model':16s} {'build s':>8s} {'ratio':>6s} {'CS s':>7s} {'ratio':>6s} "
          f"{'ME s':>7s} {'ratio':>6s}")
    for m in models:
        b = min(builds[m])
        cs, me = min(runs[(m, 'CoSimulation')]), min(runs[(m, 'ModelExchange')])
        print(f"{m.rsplit('.', 1)[-1]:16s} {b:8.1f} {b / b0:6.2f} {cs:7.2f} "
              f"{cs / s0['CoSimulation']:6.2f} {me:7.2f} {me / s0['ModelExchange']:6.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
