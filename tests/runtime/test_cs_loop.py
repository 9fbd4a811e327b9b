"""The harness's own Co-Simulation loop records what fmpy.simulate_fmu records.

pyharness.cs_loop replaces fmpy's Python loop over output points; the
reference here is fmpy itself on the same FMU, grid and start values, and the
comparison is exact (same dtype, same columns, equal values bit for bit).
"""
import fmpy
import numpy as np
import pytest
from fmpy.fmi1 import FMICallException
from fmpy.simulation import instantiate_fmu

from pyharness.cs_loop import communication_points, native_loop, simulate_cs
from runtime_fmu_helper import LogCollector


@pytest.fixture(params=[None, False], ids=["C loop", "Python loop"], autouse=True)
def loop(request):
    """Every test runs with the C loop (cs_loop.c) and with its Python fallback."""
    if request.param is None:
        assert native_loop() is not None, "cs_loop.c did not compile"
    return request.param


def _both(fmu_path, output, native=None, states=None, **kw):
    md = fmpy.read_model_description(str(fmu_path))
    ref = fmpy.simulate_fmu(str(fmu_path), fmi_type="CoSimulation", output=output, **kw)
    unzip = fmpy.extract(str(fmu_path))
    # a logger of its own: fmpy's default one goes through its logging proxy, which
    # forwards to the logger registered last, maybe one of a freed instance
    fmu = instantiate_fmu(unzip, md, fmi_type="CoSimulation", logger=LogCollector())
    try:
        if states is not None:
            states = states(md)
        own = simulate_cs(fmu, md, output=output, native=native, states=states, **kw)
    finally:
        fmu.freeInstance()
    return ref, own


def _assert_identical(ref, own):
    assert own.dtype == ref.dtype
    assert len(own) == len(ref)
    for name in ref.dtype.names:
        assert np.array_equal(own[name], ref[name]), name


@pytest.mark.parametrize("interval", [1e-2, 0.03, 0.07])
def test_same_values_as_fmpy_with_events_and_integers(fmus, interval, loop):
    # a bouncing ball: state events, an Integer output, a grid that does not
    # divide the stop time (the last step is shortened onto it)
    ref, own = _both(fmus["BouncingBall"], ["h", "v", "n_bounce", "t_bounce"], loop,
                     start_time=0.0, stop_time=1.5, output_interval=interval,
                     relative_tolerance=1e-6)
    _assert_identical(ref, own)
    assert own["n_bounce"][-1] > 0


def test_state_samples_leave_the_values_fmpys(fmus, loop):
    """With a StateSampler the C loop runs in 64 chunks and reads the states between
    them: the recorded values stay fmpy's bit for bit, and each sample is the state at
    its communication point."""
    from pyharness.fmu import StateSampler
    made = []

    def sampler(md):
        made.append(StateSampler(md, 0.0, 1.5))
        return made[0]

    ref, own = _both(fmus["BouncingBall"], ["h", "v"], loop, states=sampler,
                     start_time=0.0, stop_time=1.5, output_interval=1e-3,
                     relative_tolerance=1e-6)
    _assert_identical(ref, own)
    t, x = made[0].history()
    assert set(x) == {"h", "v"} and 60 <= len(t) <= 70
    k = np.searchsorted(own["time"], t)
    np.testing.assert_array_equal(own["time"][k], t)
    np.testing.assert_array_equal(own["h"][k], x["h"])


def test_same_values_as_fmpy_when_the_model_terminates(fmus, loop):
    ref, own = _both(fmus["SampleCounter"], ["x", "count"], loop, start_time=0.0, stop_time=1.05,
                     output_interval=0.03, start_values={"stop_count": 5})
    _assert_identical(ref, own)
    assert abs(own["time"][-1] - 0.5) < 1e-9


def test_start_values_reach_the_model(fmus, loop):
    ref, own = _both(fmus["DCMotor"], ["speed", "i", "w"], loop, start_time=0.0, stop_time=0.2,
                     output_interval=1e-3, start_values={"V": 2.0, "R": 3.0})
    _assert_identical(ref, own)
    # and they changed the run: with the default start values it differs
    _, default = _both(fmus["DCMotor"], ["speed"], start_time=0.0, stop_time=0.2,
                       output_interval=1e-3)
    assert not np.array_equal(default["speed"], own["speed"])


def test_failing_step_raises_fmpys_exception(fmus, loop):
    md = fmpy.read_model_description(str(fmus["DivZero"]))
    log = LogCollector()
    fmu = instantiate_fmu(fmpy.extract(str(fmus["DivZero"])), md, fmi_type="CoSimulation",
                          logger=log)
    progress = [None]
    try:
        with pytest.raises(FMICallException, match="fmi2DoStep"):
            simulate_cs(fmu, md, start_time=0.0, stop_time=2.0, output_interval=0.01,
                        output=[v.name for v in md.modelVariables
                                if v.causality == "output"], progress=progress,
                        native=loop)
    finally:
        fmu.freeInstance()
    assert 0.0 < progress[0] < 2.0
    assert "division by zero" in log.text()


@pytest.mark.parametrize("start, stop, dt", [(0.0, 10.0, 1e-3), (0.0, 1.0, 0.3),
                                             (0.5, 1.05, 0.1)])
def test_communication_points_are_fmpys(start, stop, dt):
    # written out from fmpy's simulateCS loop: regular points start + (k + 1) dt,
    # the last one moved onto the stop time
    k = np.arange(1, int(np.floor((stop - start) / dt + 1e-9)) + 1)
    expect = [start] + list(start + k * dt)
    if not np.isclose(expect[-1], stop, rtol=1e-9, atol=0):
        expect.append(stop)
    got = communication_points(start, stop, dt)
    assert len(got) == len(expect)
    assert got[0] == start and got[-1] == pytest.approx(stop, rel=1e-12)
    assert np.array_equal(got[1:-1], expect[1:-1])
