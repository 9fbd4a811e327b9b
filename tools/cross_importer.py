"""Every FMU of modelica/fmus.toml under two importers: ecos and fmpy, Co-Simulation.

    python tools/cross_importer.py [--fmu-dir fmus] [--only SUBSTRING] [--stop-time S]

Each FMU runs at its DefaultExperiment (stop time, step size as the communication step, no
parameters changed) on ecos (one model, no connections; :func:`pyharness.ecos_engine.
simulate_on_ecos`) and on fmpy's ``simulate_fmu(fmi_type="CoSimulation")`` with the same
communication step, and every output is compared. Both importers leave the tolerance to the
FMU (fmpy passes the DefaultExperiment's; ecos passes none and the FMU takes the same one)
and fmpy is told not to pass the stop time either (``set_stop_time=False``), as ecos does
not: the two drive the FMU with the same calls, except that ecos accumulates its time
(``t += h``), so its communication points land up to ~1e-13 s off the grid ``k*h``.

Each output is compared in a tube of ``tol * range + 1e-12 * (1 + max |y|)`` (the second
term is round-off of a signal that is itself round-off, e.g. a conserved energy's drift or a
tracking error that is exactly zero). For each FMU the table gives the largest difference
relative to the output's range, the largest ratio to the tube, the output and the time of
that ratio, and the largest offset of ecos's communication points from ``k*h``. An FMU passes
when every output stays in its tube (``--tol``, default 1e-9). The exit code is the number
of FMUs that do not.
"""

from __future__ import annotations

import argparse
import sys
import tomllib
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
if str(REPO) not in sys.path:
    sys.path.insert(0, str(REPO))

TOL = 1e-9
"""Largest difference between the importers, relative to each output's range."""


def fmu_list(fmu_dir=None):
    """Paths of the FMUs of modelica/fmus.toml (in its order)."""
    models = tomllib.loads((REPO / "modelica" / "fmus.toml").read_text())["models"]
    d = Path(fmu_dir or REPO / "fmus")
    return [d / (m.replace(".", "_") + ".fmu") for m in models]


def compare(fmu, stop_time=None, tol=TOL):
    """Run one FMU on both importers; a dict describing the largest difference."""
    import fmpy
    from pyharness.ecos_engine import simulate_on_ecos
    md = fmpy.read_model_description(str(fmu))
    de = md.defaultExperiment
    h = float(de.stepSize)
    stop = float(stop_time if stop_time is not None else de.stopTime)
    names = [v.name for v in md.modelVariables
             if v.causality == "output" and v.type in ("Real", "Integer", "Boolean")]
    te, ye = simulate_on_ecos(fmu, stop_time=stop, step=h, names=names)
    res = fmpy.simulate_fmu(str(fmu), fmi_type="CoSimulation", stop_time=stop,
                            output_interval=h, output=names, set_stop_time=False)
    yf = np.column_stack([np.asarray(res[n], dtype=float) for n in names])
    tf = np.asarray(res["time"])
    n = min(len(tf), len(te))
    worst, ratio, where = 0.0, 0.0, ("", 0.0)
    for j, name in enumerate(names):
        span = float(np.ptp(yf[:n, j]))
        d = np.abs(ye[:n, j] - yf[:n, j])
        tube = tol * span + 1e-12 * (1.0 + float(np.max(np.abs(yf[:n, j]))))
        worst = max(worst, float(np.max(d)) / span if span > 0 else float(np.max(d)))
        k = int(np.argmax(d))
        if d[k] / tube > ratio:
            ratio, where = float(d[k] / tube), (name, float(tf[k]))
    k = np.arange(len(te))
    return {"fmu": Path(fmu).stem, "outputs": len(names), "samples": n,
            "samples_ecos": len(te), "samples_fmpy": len(tf), "max_rel_diff": worst,
            "tube_ratio": ratio,
            "signal": where[0], "time": where[1],
            "grid_offset": float(np.max(np.abs(te - float(de.startTime or 0.0) - k * h)))}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--fmu-dir", default=None)
    ap.add_argument("--only", default=None)
    ap.add_argument("--stop-time", type=float, default=None)
    ap.add_argument("--tol", type=float, default=TOL)
    args = ap.parse_args(argv)
    bad = 0
    print(f"{'FMU':45s} {'outputs':>7s} {'samples':>7s} {'max |diff|/range':>16s} "
          f"{'/ tube':>8s}  {'where':28s} {'ecos t - k*h':>12s}")
    for f in fmu_list(args.fmu_dir):
        if args.only and args.only not in f.stem:
            continue
        r = compare(f, args.stop_time, args.tol)
        ok = r["tube_ratio"] <= 1.0 and r["samples_ecos"] == r["samples_fmpy"]
        bad += not ok
        print(f"{r['fmu']:45s} {r['outputs']:7d} {r['samples']:7d} "
              f"{r['max_rel_diff']:16.2e} {r['tube_ratio']:8.2g}  "
              f"{r['signal'] + ' @ ' + format(r['time'], 'g'):28s} "
              f"{r['grid_offset']:12.1e}{'' if ok else '  <-- differs'}")
    return bad


if __name__ == "__main__":
    sys.exit(main())
