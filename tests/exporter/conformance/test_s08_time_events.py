"""Specification section 8.5 (events and synchronization) and 3.7.5 (sample): a time event
(sample(0, 0.01), time >= 0.25) happens at its instant, once, whatever the importer's
communication grid. An importer that accumulates its time in floating point (t += h), or whose
points land 1e-13 s before or after the ticks, must see the same sampled updates as one on the
exact grid: an event within rounding of a communication point is taken at its exact time, in
the step that ends there (Co-Simulation) or in the event mode entered there (Model Exchange).
References: closed forms of the sampled sums and of the state x; the exact-grid run."""
import fmpy
import numpy as np
import pytest
from fmpy.fmi2 import FMU2Model, FMU2Slave

MO = "TimeEvents.mo"
CLS = "TimeEvents.SampledGrid"
H, N = 0.01, 50                 # 50 communication steps of 10 ms, one tick per step
OUT = ("n", "yu", "yc", "s", "w")

GRIDS = {
    "exact": lambda k, t: k * H,
    "1e-13 early": lambda k, t: k * H - 1e-13,
    "1e-13 late": lambda k, t: k * H + 1e-13,
    "accumulated": lambda k, t: t + H,           # 0.060000000000000005, 0.35000000000000014...
}


def u_of(k):
    """The input the importer sets at its k-th communication point."""
    return np.cos(7 * k * H)


def x_exact(t):
    """der(x) = -x + w, x(0) = 1, w = 1 from t = 0.25."""
    return np.exp(-t) if t < 0.25 else 1 + (np.exp(-0.25) - 1) * np.exp(-(t - 0.25))


def reference(k, input_lag):
    """Values after the tick at t_k = k H. input_lag = 1: the tick at the end of a CS step
    reads the input held over that step (set at t_{k-1}); 0: the input set at t_k (ME)."""
    ticks = np.arange(k + 1) * H
    ins = [u_of(max(j - input_lag, 0)) for j in range(k + 1)]
    return dict(n=k + 1, yu=sum(ins), yc=float(np.sum(np.sin(10 * ticks) + ticks)),
                s=0.01 * sum(x_exact(tj) for tj in ticks), w=1.0 if k * H >= 0.25 else 0.0)


def open_model(path, cls):
    md = fmpy.read_model_description(path)
    unzip = fmpy.extract(path)
    iface = md.coSimulation if cls is FMU2Slave else md.modelExchange
    fmu = cls(guid=md.guid, unzipDirectory=unzip, modelIdentifier=iface.modelIdentifier,
              instanceName="grid")
    vr = {v.name: v.valueReference for v in md.modelVariables}
    return fmu, vr


def run_cs(path, grid):
    fmu, vr = open_model(path, FMU2Slave)
    fmu.instantiate()
    fmu.setupExperiment(tolerance=1e-8, startTime=0.0, stopTime=N * H)
    fmu.enterInitializationMode()
    fmu.setReal([vr["u"]], [u_of(0)])
    fmu.exitInitializationMode()
    rows = [fmu.getReal([vr[n] for n in OUT])]
    t = 0.0
    for k in range(N):
        t_next = grid(k + 1, t)
        fmu.setReal([vr["u"]], [u_of(k)])
        fmu.doStep(currentCommunicationPoint=t, communicationStepSize=t_next - t)
        t = t_next
        rows.append(fmu.getReal([vr[n] for n in OUT]))
    fmu.terminate()
    fmu.freeInstance()
    return np.array(rows)


def event_iteration(fmu):
    while True:
        info = fmu.newDiscreteStates()
        if not info[0]:                      # newDiscreteStatesNeeded
            return info[4], info[5]          # nextEventTimeDefined, nextEventTime


def run_me(path, grid):
    """A minimal ME importer: explicit Euler on the grid, an event where its time is close
    (relative 1e-9, as fmpy's isclose) to the FMU's next event time."""
    fmu, vr = open_model(path, FMU2Model)
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.setReal([vr["u"]], [u_of(0)])
    fmu.exitInitializationMode()
    defined, t_event = event_iteration(fmu)
    fmu.enterContinuousTimeMode()
    rows = [fmu.getReal([vr[n] for n in OUT])]
    nx = 1
    x = np.zeros(nx)
    dx = np.zeros(nx)
    fmu.getContinuousStates(x.ctypes.data_as(fmpy.fmi2.POINTER(fmpy.fmi2.fmi2Real)), nx)
    t = 0.0
    for k in range(N):
        t_next = grid(k + 1, t)
        fmu.getDerivatives(dx.ctypes.data_as(fmpy.fmi2.POINTER(fmpy.fmi2.fmi2Real)), nx)
        x = x + (t_next - t) * dx
        t = t_next
        fmu.setTime(t)
        fmu.setContinuousStates(x.ctypes.data_as(fmpy.fmi2.POINTER(fmpy.fmi2.fmi2Real)), nx)
        fmu.completedIntegratorStep()
        fmu.setReal([vr["u"]], [u_of(k + 1)])
        if defined and (t >= t_event or np.isclose(t, t_event, rtol=1e-9, atol=0)):
            fmu.enterEventMode()
            defined, t_event = event_iteration(fmu)
            fmu.enterContinuousTimeMode()
            fmu.getContinuousStates(x.ctypes.data_as(fmpy.fmi2.POINTER(fmpy.fmi2.fmi2Real)), nx)
        rows.append(fmu.getReal([vr[n] for n in OUT]))
    fmu.terminate()
    fmu.freeInstance()
    return np.array(rows)


@pytest.mark.parametrize("grid", list(GRIDS))
def test_cs_sampled_updates_do_not_depend_on_the_grid(cfmu, grid):
    path = cfmu(MO, CLS)
    rows = run_cs(path, GRIDS[grid])
    exact = run_cs(path, GRIDS["exact"])
    # the same discrete values at every communication point, bit for bit
    np.testing.assert_array_equal(rows[:, :3], exact[:, :3])
    np.testing.assert_array_equal(rows[:, 4], exact[:, 4])
    np.testing.assert_allclose(rows[:, 3], exact[:, 3], rtol=0, atol=1e-12)
    for k in range(N + 1):
        ref = reference(k, input_lag=1)
        assert rows[k, 0] == ref["n"], (grid, k)
        assert rows[k, 1] == pytest.approx(ref["yu"], abs=1e-12), (grid, k)
        assert rows[k, 2] == pytest.approx(ref["yc"], abs=1e-12), (grid, k)
        assert rows[k, 3] == pytest.approx(ref["s"], abs=1e-9), (grid, k)
        assert rows[k, 4] == ref["w"], (grid, k)


@pytest.mark.parametrize("grid", list(GRIDS))
def test_me_time_events_do_not_depend_on_the_grid(cfmu, grid):
    path = cfmu(MO, CLS)
    rows = run_me(path, GRIDS[grid])
    exact = run_me(path, GRIDS["exact"])
    np.testing.assert_array_equal(rows[:, [0, 1, 2, 4]], exact[:, [0, 1, 2, 4]])
    np.testing.assert_allclose(rows[:, 3], exact[:, 3], rtol=0, atol=1e-12)
    for k in range(N + 1):
        ref = reference(k, input_lag=0)
        assert rows[k, 0] == ref["n"], (grid, k)
        assert rows[k, 1] == pytest.approx(ref["yu"], abs=1e-12), (grid, k)
        assert rows[k, 2] == pytest.approx(ref["yc"], abs=1e-12), (grid, k)
        assert rows[k, 3] == pytest.approx(ref["s"], abs=1e-3), (grid, k)   # explicit Euler
        assert rows[k, 4] == ref["w"], (grid, k)
