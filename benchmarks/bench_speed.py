"""Where users wait: the scenarios on their own tolerance and output grid, side by side.

Measured in one run on this machine, in CPU seconds of the process (see
:func:`best`), and printed as ratios (the machine is shared and noisy; only
ratios of figures measured together mean something):

1. the 10 s thesis-mode FEL and OTC scenarios (``arm_fel``, ``arm_otc``) at
   their scenario tolerance and 1 ms grid: today's route (fmpy's Co-Simulation
   loop over the FMU, solver restarting after every time event:
   ``PYHARNESS_RT_SOLVER=legacy``) against the harness's route now
   (:mod:`pyharness.cs_loop`, the solver keeping its step size over events
   that leave the continuous part unchanged); fmpy's Model Exchange with
   CVODE on the same FMU as the peer; target now / today <= 1/10;
2. the PD and CTC+FFC arm scenarios (``arm_pd``, ``arm_ctc_ffc``) on the
   1 ms grid against the solver alone (one communication step over the whole
   run), target <= 2x; peers: fmpy's loop on the same FMU, fmpy ME + CVODE,
   scipy LSODA on NumPy equations of the same closed loop
   (:mod:`pyharness.reference.closed_loop`);
3. the solver's counters of each scenario (steps, rejections, right-hand
   sides, Jacobians, time events) and the cost per right-hand side.

Every route is instantiated from the same extracted folder (extraction is a
one-off cost, not simulation) and records the scenario's signals.

    python benchmarks/bench_speed.py [--repeat N] [--scenarios arm_pd,...]
"""

from __future__ import annotations

import argparse
import os

# one thread for NumPy's BLAS: its idle worker threads would count in the CPU time
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")
import re
import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

import fmpy  # noqa: E402
import numpy as np  # noqa: E402
from fmpy.simulation import instantiate_fmu  # noqa: E402

from pyharness import runner  # noqa: E402
from pyharness import scenarios as sc  # noqa: E402
from pyharness.cs_loop import simulate_cs  # noqa: E402
from pyharness.fmu import LogCollector  # noqa: E402

LEGACY = "PYHARNESS_RT_SOLVER"


class Case:
    """One scenario's FMU, settings and start values, extracted once."""

    def __init__(self, name):
        sets = sc.load_parameter_sets(sc.DEFAULT_SCENARIO_DIR)
        s = sc.load_scenario(name, sc.DEFAULT_SCENARIO_DIR, parameter_sets=sets)
        self.name, self.s = name, s
        self.info = runner.read_fmu(sc.DEFAULT_FMU_DIR / f"{s.fmu}.fmu")
        self.md = self.info.model_description
        values, _ = sc.resolve_parameters(s, sets)
        self.start_values = {k: runner.coerce_value(self.info.variables[k], v)
                             for k, v in values.items()}
        self.unzip = fmpy.extract(str(self.info.path))
        self.kw = dict(start_time=s.start_time, stop_time=s.stop_time,
                       relative_tolerance=s.relative_tolerance,
                       output_interval=s.output_interval, start_values=self.start_values)
        self.output = list(s.signals)

    def own(self, interval=None, legacy=False, log=None):
        """The harness's loop (interval=stop: the solver alone, one communication step)."""
        kw = dict(self.kw)
        if interval is not None:
            kw["output_interval"] = interval
        with _solver(legacy):
            # always a logger of its own (fmpy's default one forwards through its
            # logging proxy to the logger registered last, maybe a freed one)
            fmu = instantiate_fmu(self.unzip, self.md, fmi_type="CoSimulation",
                                  debug_logging=log is not None,
                                  logger=log if log is not None else LogCollector())
        try:
            return simulate_cs(fmu, self.md, output=self.output, **kw)
        finally:
            fmu.freeInstance()

    def fmpy_cs(self, legacy=False):
        with _solver(legacy):
            # fmpy reads the variable at fmi2Instantiate, inside simulate_fmu
            return fmpy.simulate_fmu(self.unzip, model_description=self.md, validate=False,
                                     fmi_type="CoSimulation", output=self.output,
                                     logger=LogCollector(), **self.kw)

    def fmpy_me(self):
        return fmpy.simulate_fmu(self.unzip, model_description=self.md, validate=False,
                                 fmi_type="ModelExchange", output=self.output,
                                 logger=LogCollector(), **self.kw)

    def statistics(self, legacy=False):
        msgs = []
        self.own(legacy=legacy, log=lambda *a: msgs.append(a[-1]))
        for m in msgs:
            txt = m.decode() if isinstance(m, bytes) else str(m)
            if "integrator statistics" in txt:
                passed = re.search(r"passed inside a step (\d+)", txt)
                return {k: int(v) for k, v in re.findall(r"(\w+)=(\d+)", txt)} | {
                    "quiet": int(re.search(r"unchanged (\d+)", txt).group(1)),
                    "passed": int(passed.group(1)) if passed else 0}
        return {}


class _solver:
    """PYHARNESS_RT_SOLVER=legacy (legacy=True) or =land (legacy="land") while
    instantiating (read by fmi2Instantiate)."""

    def __init__(self, legacy):
        self.legacy = legacy

    def __enter__(self):
        if self.legacy:
            os.environ[LEGACY] = "land" if self.legacy == "land" else "legacy"

    def __exit__(self, *exc):
        os.environ.pop(LEGACY, None)


def best(fn, repeat):
    """Best of ``repeat`` runs in CPU seconds of this process: every route runs here
    (the FMU is a library loaded into it, fmpy's CVODE too), single-threaded, so on an
    idle machine this is the wall time, and on a shared one it leaves out the time
    the process waited for a core."""
    times = []
    for _ in range(repeat):
        t0 = time.process_time()
        fn()
        times.append(time.process_time() - t0)
    return min(times)


def closed_loop_lsoda(name, case):
    """scipy LSODA on the NumPy equations of the PD / CTC+FFC closed loop, same grid."""
    from pyharness.reference import closed_loop, params, trajectory
    p = case.start_values
    ref = trajectory.PickAndPlace(offset=p.get("ref_offset", 0.0),
                                  amplitude=p.get("ref_amplitude", 10.0), startTime=0.0,
                                  holdTime=1.0, moveTime=1.5, blendTime=0.3)
    t = np.arange(0.0, case.s.stop_time + 1e-12, case.s.output_interval)
    extra = {}
    if name == "arm_ctc_ffc":
        extra = dict(computed_torque=params.ARM_NOMINAL, feed_forward=params.MOTOR_NOMINAL)
    rtol = case.s.relative_tolerance

    def run():
        closed_loop.simulate_arm_system(t, control="pd", Kp=9.42, Kd=0.0345,
                                        references=(ref, ref), method="LSODA",
                                        rtol=rtol, atol=rtol, **extra)
    return run


def same(a, b):
    return all(np.array_equal(a[f], b[f]) for f in a.dtype.names)


def bench_neural(name, repeat, with_me):
    c = Case(name)
    print(f"\n{name}: {c.s.stop_time:g} s, rtol {c.s.relative_tolerance:g}, output every "
          f"{c.s.output_interval:g} s ({len(c.output)} signals), best of {repeat}")
    today = best(lambda: c.fmpy_cs(legacy=True), repeat)
    now = best(lambda: c.own(), repeat)
    alone = best(lambda: c.own(interval=c.s.stop_time), repeat)
    legacy_own = best(lambda: c.own(legacy=True), repeat)
    land = best(lambda: c.own(legacy="land"), repeat)
    land_alone = best(lambda: c.own(interval=c.s.stop_time, legacy="land"), repeat)
    rows = [("today: fmpy CS loop, solver restarting at every event", today),
            ("  the same solver through the harness's loop", legacy_own),
            ("before: harness loop, steps ending on every time event", land),
            ("  the same, solver alone (one communication step)", land_alone),
            ("now: harness loop, steps passing quiet time events", now),
            ("  solver alone (one communication step)", alone)]
    if with_me:
        rows.append(("peer: fmpy Model Exchange + CVODE", best(c.fmpy_me, 1)))
    print(f"  {'route':62s} {'best [cpu s]':>12s} {'/ today':>8s}")
    for label, w in rows:
        print(f"  {label:62s} {w:12.3f} {w / today:8.3f}")
    print(f"  now / before = {now / land:.3f}, solver alone now / before = "
          f"{alone / land_alone:.3f}")
    print(f"  now / today = {now / today:.3f} (target <= 0.1); results of the two routes "
          f"identical: {same(c.fmpy_cs(legacy=True), c.own(legacy=True))} (same solver), "
          f"max |change| of the solution over the signals with the new solver: "
          f"{_max_change(c):.2e} (against steps ending on every time event: "
          f"{_max_change(c, 'land'):.2e})")
    _counters(c, alone)


def _max_change(c, before=True):
    a, b = c.own(legacy=True if before is True else before), c.own()
    return max(float(np.max(np.abs(a[f] - b[f]))) for f in c.output)


def _counters(c, alone):
    for legacy in (True, "land", False):
        st = c.statistics(legacy=legacy)
        if not st:
            continue
        steps = st.get("steps", 0)
        label = {True: "legacy", "land": "before", False: "now"}[legacy]
        print(f"  {label:6s}: steps {steps}, rejected "
              f"{st.get('rejected', 0)}, rhs {st.get('rhs', 0)} "
              f"({st.get('rhs', 0) / max(steps, 1):.1f} per step), jacobians "
              f"{st.get('jacobians', 0)}, time events {st.get('time_events', 0)} (continuous "
              f"part unchanged {st.get('quiet', 0)}, passed inside a step {st.get('passed', 0)})"
              + ("" if legacy else f"; {alone / max(st.get('rhs', 1), 1) * 1e6:.2f} us per "
                 "rhs (solver-alone CPU time / rhs)"))


def bench_arm(name, repeat, with_me):
    c = Case(name)
    print(f"\n{name}: {c.s.stop_time:g} s, rtol {c.s.relative_tolerance:g}, output every "
          f"{c.s.output_interval:g} s ({len(c.output)} signals), best of {repeat}")
    alone = best(lambda: c.own(interval=c.s.stop_time), repeat)
    grid = best(lambda: c.own(), repeat)
    fmpy_loop = best(lambda: c.fmpy_cs(), repeat)
    rows = [("solver alone (one communication step)", alone),
            ("harness loop on the 1 ms grid", grid),
            ("fmpy CS loop on the 1 ms grid", fmpy_loop)]
    if with_me:
        rows.append(("peer: fmpy Model Exchange + CVODE", best(c.fmpy_me, 1)))
    rows.append(("peer: scipy LSODA on NumPy equations", best(closed_loop_lsoda(name, c), 1)))
    n = len(c.own())
    print(f"  {'route':62s} {'best [cpu s]':>12s} {'/ alone':>8s}")
    for label, w in rows:
        print(f"  {label:62s} {w:12.3f} {w / alone:8.2f}")
    print(f"  grid / alone = {grid / alone:.2f} (target <= 2); cost per output point: harness "
          f"{(grid - alone) / n * 1e6:.2f} us, fmpy {(fmpy_loop - alone) / n * 1e6:.2f} us "
          f"(FMU's interpolation and output evaluation included)")
    _counters(c, alone)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--scenarios", default="arm_fel,arm_otc,arm_pd,arm_ctc_ffc")
    ap.add_argument("--no-me", action="store_true", help="skip fmpy Model Exchange + CVODE")
    args = ap.parse_args(argv)
    for name in args.scenarios.split(","):
        if name in ("arm_fel", "arm_otc"):
            bench_neural(name, args.repeat, not args.no_me)
        else:
            bench_arm(name, args.repeat, not args.no_me)


if __name__ == "__main__":
    main()
