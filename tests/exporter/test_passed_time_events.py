"""Co-Simulation steps that pass time events: after a quiet time event (one that left states,
derivatives and indicators unchanged) a step may run over the next ones, which are handled on
the step's continuous extension at their exact times; an event that changes a derivative or a
state, at the event or just after it, must still be the point where the solution restarts.
References: closed forms of the ODE, the 1 ms tick count, the state at the ticks."""
import numpy as np
import pytest

from exporter_helpers import simulate

T_D, T_K, T_R = 0.2005, 0.3005, 0.6005
OUT = ["x", "y", "w", "xs", "n"]


def x_exact(t):
    t = np.asarray(t, dtype=float)
    return np.where(t >= T_R, 2.0, 1.0) * np.exp(-t)


def reference(t):
    ticks = np.floor(t / 1e-3 + 1e-6) * 1e-3          # the last tick at or before t
    return dict(x=x_exact(t), y=np.sin(t) + np.clip(t - T_K, 0, None),
                w=0.5 * np.clip(t - T_D, 0, None) ** 2, xs=x_exact(ticks),
                n=np.floor(t / 1e-3 + 1e-6) + 1)


@pytest.mark.parametrize("dt", [1e-3, 1e-2, 3.7e-3])
@pytest.mark.parametrize("solver", ["pass", "land"])
def test_steps_over_quiet_time_events_land_on_the_others(fmu, monkeypatch, dt, solver):
    if solver == "land":
        monkeypatch.setenv("PYHARNESS_RT_SOLVER", "land")
    p = fmu("PassedEvents.mo", "PassedEvents.Mixed")
    r = simulate(p, OUT, stop=1.0, dt=dt, fmi_type="CoSimulation", relative_tolerance=1e-8)
    t = r["time"]
    ref = reference(t)
    np.testing.assert_array_equal(r["n"], ref["n"])
    for name in ("x", "y", "w", "xs"):
        np.testing.assert_allclose(r[name], ref[name], rtol=0, atol=2e-8, err_msg=name)
