"""Time events, sampled when-clauses, state events with reinit."""
import numpy as np

from exporter_helpers import BOTH, at, simulate


@BOTH
def test_time_event_located_exactly(fmu, fmi_type):
    p = fmu("Events.mo", "Events.TimeEvent")
    # output grid 0.03 does not hit 0.5: the step must still stop there
    r = simulate(p, ["x", "u"], stop=0.99, dt=0.03, fmi_type=fmi_type)
    t = r["time"]
    keep = ~np.isclose(t, 0.5)
    np.testing.assert_allclose(r["x"][keep], 2*np.clip(t[keep] - 0.5, 0, None), atol=1e-9)
    assert np.isclose(at(r, 0.51, "x"), 0.02, atol=1e-9)
    assert at(r, 0.48, "u") == 0 and at(r, 0.51, "u") == 2


@BOTH
def test_sampled_counter_exact(fmu, fmi_type):
    p = fmu("Events.mo", "Events.Sampled")
    r = simulate(p, ["n", "tLast"], stop=1.05, dt=0.05, fmi_type=fmi_type)
    for k in range(11):                 # midpoints between samples at 0, 0.1, ..., 1.0
        tm = 0.05 + 0.1*k
        assert at(r, tm, "n") == k + 1, tm
        assert np.isclose(at(r, tm, "tLast"), 0.1*k, atol=1e-12), tm


@BOTH
def test_bouncing_ball_state_event(fmu, fmi_type):
    p = fmu("Events.mo", "Events.BouncingBall")
    r = simulate(p, ["h", "v", "bounces", "tBounce"], stop=0.7, dt=0.05, fmi_type=fmi_type)
    g, e, h0 = 9.81, 0.8, 1.0
    tb = np.sqrt(2*h0/g)
    assert at(r, 0.7, "bounces") == 1
    assert abs(at(r, 0.7, "tBounce") - tb) < 1e-6
    v1 = e*g*tb                          # rebound speed
    dt = 0.7 - tb
    assert np.isclose(at(r, 0.7, "v"), v1 - g*dt, atol=1e-5)
    assert np.isclose(at(r, 0.7, "h"), v1*dt - 0.5*g*dt**2, atol=1e-5)
    assert np.isclose(at(r, 0.4, "h"), h0 - 0.5*g*0.4**2, atol=1e-7)
