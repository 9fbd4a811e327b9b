"""Specification section 8.5 (events and synchronization): "the integration is halted and an
event occurs whenever an event-generating expression, e.g. x > 2, changes its value". A
relation on continuous quantities is an event indicator wherever it occurs, also as the
condition of a when-clause, and every change of its value is an event, however short the time
it spends on the other side. In Co-Simulation the FMU's own solver must therefore never step
over two crossings of an indicator (same sign at both ends of a step), also when the model has
no continuous states at all. References: closed-form crossing times."""
import numpy as np
import pytest

from conformance_helpers import BOTH, at, simulate

MO = "StateEvents.mo"
EVENT_TOL = 1e-6        # located event times


def sine_crossings(stop):
    """sin(2 pi t) = 0.5 rising at 1/12 + k, falling at 5/12 + k."""
    k = np.arange(int(stop) + 1)
    up, down = 1 / 12 + k, 5 / 12 + k
    return up[up <= stop], down[down <= stop]


def count_until(times, t):
    return int(np.sum(times <= t))


def last_before(times, t, default=-1.0):
    past = times[times <= t]
    return past[-1] if past.size else default


@BOTH
@pytest.mark.parametrize("dt", [0.01, 0.5])
def test_when_relation_without_states(cfmu, fmi_type, dt):
    """No continuous states: the relation sin(2*pi*time) > 0.5 alone must stop the solver."""
    stop = 3.0
    r = simulate(cfmu(MO, "StateEvents.SineCounter"), ["nUp", "nDown", "tUp", "tDown"],
                 stop=stop, dt=dt, fmi_type=fmi_type)
    up, down = sine_crossings(stop)
    for t in r["time"]:
        if np.min(np.abs(np.concatenate([up, down]) - t)) < 1e-3:
            continue                      # an output row at a crossing: either side is right
        assert at(r, t, "nUp") == count_until(up, t), t
        assert at(r, t, "nDown") == count_until(down, t), t
        assert abs(at(r, t, "tUp") - last_before(up, t)) < EVENT_TOL, t
        assert abs(at(r, t, "tDown") - last_before(down, t)) < EVENT_TOL, t
    assert at(r, stop, "nUp") == 3 and at(r, stop, "nDown") == 3


def ball_events(g=9.81, e=0.9, h0=1.0, hc=0.5, stop=3.0):
    """Closed form of the bouncing ball: bounce times, rising crossings of h = hc."""
    t = np.sqrt(2 * h0 / g)
    v = e * g * t                          # speed just after the bounce
    bounces, ups = [], []
    while t <= stop:
        bounces.append(t)
        disc = v * v - 2 * g * hc
        if disc > 0:                       # the next apex v^2/(2g) is above hc
            ups.append(t + (v - np.sqrt(disc)) / g)
        t += 2 * v / g
        v *= e
    return np.array(bounces), np.array([u for u in ups if u <= stop])


@BOTH
@pytest.mark.parametrize("dt", [0.01, 0.5])
def test_short_excursion_above_a_level_is_an_event(cfmu, fmi_type, dt):
    """After each bounce the ball rises above hc = 0.5 for a fraction of its flight: the
    rising crossing of `h > hc` (same sign of h - hc at both ends of a long step) counts."""
    stop = 3.0
    r = simulate(cfmu(MO, "StateEvents.BallUpCrossing"),
                 ["h", "bounces", "tBounce", "nUp", "tUp"], stop=stop, dt=dt, fmi_type=fmi_type)
    bounces, ups = ball_events(stop=stop)
    assert len(ups) == 3 and len(bounces) == 4
    for t in r["time"]:
        if np.min(np.abs(np.concatenate([bounces, ups]) - t)) < 1e-3:
            continue
        assert at(r, t, "bounces") == count_until(bounces, t), t
        assert at(r, t, "nUp") == count_until(ups, t), t
        assert abs(at(r, t, "tUp") - last_before(ups, t)) < EVENT_TOL, t
        assert abs(at(r, t, "tBounce") - last_before(bounces, t)) < EVENT_TOL, t
