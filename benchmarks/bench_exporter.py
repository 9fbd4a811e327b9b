"""Wall time of one simulation: FMU through fmpy (ME + CVODE, CS) vs scipy on NumPy equations.

The same physics, the same simulated time, the same relative tolerance (1e-6)
and output grid, measured side by side in one run and reported as ratios
(the machines are noisy; only ratios measured together mean something).

    python benchmarks/bench_exporter.py [--repeat N]
"""

import argparse
import statistics
import time
from pathlib import Path

import fmpy
import numpy as np

from pyharness.reference import closed_loop, motor, params, trajectory

REPO = Path(__file__).resolve().parents[1]
FMUS = REPO / "fmus"


def best_of(fn, repeat):
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return min(times), statistics.median(times)


def bench_case(name, fmu, stop, interval, scipy_fn, repeat):
    fmu = str(fmu)
    unzip = fmpy.extract(fmu)   # extraction is a one-off cost, not simulation
    md = fmpy.read_model_description(fmu)
    rows = {}
    for label, kind in (("FMU Co-Simulation (RODAS4)", "CoSimulation"),
                        ("FMU Model Exchange (fmpy CVODE)", "ModelExchange")):
        rows[label] = best_of(lambda: fmpy.simulate_fmu(
            unzip, model_description=md, fmi_type=kind, stop_time=stop,
            output_interval=interval, relative_tolerance=1e-6), repeat)
    # the solver alone: one communication step over the whole interval (fmpy's Python loop
    # over output points excluded) -- shows what the per-output-point overhead costs
    rows["  (CS solver alone: one communication step)"] = best_of(lambda: fmpy.simulate_fmu(
        unzip, model_description=md, fmi_type="CoSimulation", stop_time=stop,
        output_interval=stop, relative_tolerance=1e-6), repeat)
    rows["scipy solve_ivp (Radau) on NumPy equations"] = best_of(scipy_fn, repeat)
    ref = rows["scipy solve_ivp (Radau) on NumPy equations"][0]
    print(f"\n{name}: {stop} s simulated, output every {interval} s, best of {repeat}")
    print(f"  {'route':48s} {'best [s]':>10s} {'median [s]':>11s} {'scipy / route':>14s}")
    for label, (best, med) in rows.items():
        print(f"  {label:48s} {best:10.4f} {med:11.4f} {ref / best:14.1f}x")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=5)
    args = ap.parse_args(argv)
    mp = params.MOTOR_NOMINAL

    def motor_scipy():
        t = np.arange(0, 1.0 + 1e-12, 1e-3)
        motor.simulate_motor(mp, 1.0, t, tauL=lambda tt: 0.5 / 50 if tt >= 0.5 else 0.0,
                             rtol=1e-6, atol=1e-9)

    bench_case("motor_step (DC motor, 1 V, load step at 0.5 s)",
               FMUS / "ArmTracking_Scenarios_MotorStep.fmu", 1.0, 1e-3, motor_scipy, args.repeat)

    ref = trajectory.PickAndPlace(offset=0.0, amplitude=10.0, startTime=0.0, holdTime=1.0,
                                  moveTime=1.5, blendTime=0.3)

    def arm_pd_scipy():
        t = np.arange(0, 10.0 + 1e-12, 1e-2)
        closed_loop.simulate_arm_system(t, control="pd", Kp=9.42, Kd=0.0345,
                                        references=(ref, ref), rtol=1e-6, atol=1e-9)

    bench_case("arm_pd (2 motors, gears, arm, PD only)",
               FMUS / "ArmTracking_Scenarios_ArmPD.fmu", 10.0, 1e-2, arm_pd_scipy, args.repeat)

    def arm_scipy():
        t = np.arange(0, 10.0 + 1e-12, 1e-2)
        closed_loop.simulate_arm_system(
            t, control="pd", Kp=9.42, Kd=0.0345, references=(ref, ref),
            computed_torque=params.ARM_NOMINAL, feed_forward=mp, rtol=1e-6, atol=1e-9)

    bench_case("arm_ctc_ffc (2 motors, gears, arm, PD + computed torque + feed-forward)",
               FMUS / "ArmTracking_Scenarios_ArmCTCFFC.fmu", 10.0, 1e-2, arm_scipy, args.repeat)


if __name__ == "__main__":
    main()
