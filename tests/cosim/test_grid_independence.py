"""Results do not depend on the importer's communication grid.

The online-learning FMUs (Scenarios.ArmFELOnline, Scenarios.ArmOTCOnline) update their
network weights in `when sample(0, nn_Ts)` clauses, nn_Ts = 20 ms. An importer whose
communication points are rounded (time accumulated as t += h, as ecos does, or points a
rounding error before or after the exact grid) must see the same sampled updates at the
same communication points as one on the exact grid t_k = k*h: a time event within rounding
of a communication point is taken at its exact time, in the step that ends there.

Each FMU is driven as a Co-Simulation FMU with fmpy's FMU2Slave (instantiate,
setupExperiment with the scenario's tolerance, the scenario's parameters, initialization,
fmi2DoStep loop) at h = 1 ms over 0-6 s (moves, holds and the disturbance switching on at
5 s) on four grids: exact k*h, accumulated, k*h - 1e-13 and k*h + 1e-13. The network
outputs nn_y1, nn_y2 and the motor angles qm1, qm2 at every point must equal the exact run's
within 1e-8 * max(1, peak |x|) (1e-8 to 1e-7 V, 1e-7 rad here): ten times below the
solver's own tolerance (rtol = atol = 1e-7), well above what the grids still change (up to
3e-11 V and 2e-10 rad over 0-6 s, 3e-9 rad once over 0-10 s: the first step after an event
spans to the next communication point, so the grids move the solver's steps by rounding
errors). An update observed one communication step late, as an importer 1e-13 s early saw
before time events near communication points were taken at their exact time, changed nn_y1
by up to 0.74 V (FEL) and 0.35 V (OTC); the test fails on FMUs built before that change.
"""
import numpy as np
import pytest

from comm_grid_helpers import GRIDS, H, SlaveRunner, grid_points, scenario_settings
from cosim_helpers import fmu_path

SCENARIOS = ("arm_fel_online", "arm_otc_online")
T_END = 6.0
N = round(T_END / H)
TICK = 20                      # communication steps per sample period (nn_Ts = 20 ms)
SIGNALS = ("nn_y1", "nn_y2", "qm1", "qm2")
NN = (0, 1)                    # columns of the network outputs
REL_TOL = 1e-8                 # of max(1, peak |x|) over the exact run


@pytest.fixture(scope="module", params=SCENARIOS)
def runs(request):
    """Scenario name and {grid: outputs at every communication point}."""
    stem, tol, values = scenario_settings(request.param)
    runner = SlaveRunner(fmu_path(stem))
    try:
        out = {g: runner.run(grid_points(g, N), SIGNALS, tol, values) for g in GRIDS}
    finally:
        runner.close()
    return request.param, out


def bounds(exact):
    return REL_TOL * np.maximum(1.0, np.abs(exact).max(axis=0))


def test_rounded_grids_straddle_the_ticks():
    """The accumulated grid lands both before and after sample instants (else it tests
    nothing), by rounding errors only; the shifted grids are where they are meant to be."""
    k = np.arange(N + 1)
    acc = grid_points("accumulated", N) - k * H
    ticks = (k % TICK == 0) & (k > 0)
    assert np.sum(ticks & (acc < 0)) > 10 and np.sum(ticks & (acc > 0)) > 10
    assert np.abs(acc).max() < 1e-12
    assert np.allclose(grid_points("early", N)[1:] - k[1:] * H, -1e-13, rtol=0, atol=1e-15)
    assert np.allclose(grid_points("late", N)[1:] - k[1:] * H, 1e-13, rtol=0, atol=1e-15)


def test_sampled_updates_are_visible(runs):
    """The weight updates change the network outputs at the ticks by far more than the
    tolerance, so an update seen one communication step late would fail the comparison."""
    name, out = runs
    ex = out["exact"]
    # |y_k - 2 y_{k-1} + y_{k-2}| at ticks k: the jump of the sampled update
    second = np.abs(ex[2:] - 2 * ex[1:-1] + ex[:-2])
    k = np.arange(2, N + 1)
    jumps = second[k % TICK == 0][:, NN].max(axis=0)
    assert np.all(jumps > 1e4 * bounds(ex)[list(NN)]), (name, jumps)


@pytest.mark.parametrize("grid", [g for g in GRIDS if g != "exact"])
def test_rounded_grid_equals_exact_grid(runs, grid, record_property):
    name, out = runs
    ex, other = out["exact"], out[grid]
    diff = np.abs(other - ex)
    worst = diff.max(axis=0)
    bound = bounds(ex)
    line = (f"{name} {grid} vs exact, 0-{T_END:g} s, h = {H:g} s: max |diff| "
            + ", ".join(f"{s} {w:.2e} (bound {b:.1e})" for s, w, b in zip(SIGNALS, worst, bound)))
    print("\n" + line)
    record_property(f"grid {name} {grid}", line)
    bad = np.nonzero((diff > bound).any(axis=1))[0]
    if len(bad):
        k = int(bad[0])
        pytest.fail(f"{line}\nfirst exceeded at communication point {k} (t = {k * H:.3f} s, "
                    f"{'a' if k % TICK == 0 else 'not a'} sample instant): "
                    + ", ".join(f"{s} {e:.12g} vs {o:.12g}"
                                for s, e, o in zip(SIGNALS, ex[k], other[k])))
