"""Tests of the shared FMI 2.0 runtime with hand-written model C files."""
import ctypes
import math
import re
import shutil

import fmpy
import fmpy.validation
import numpy as np
import pytest
from fmpy.fmi1 import FMICallException
from scipy.integrate import solve_ivp

from runtime_fmu_helper import FMI_HEADERS, LogCollector, open_fmu

BOTH = ["ModelExchange", "CoSimulation"]

# DC motor data (thesis values)
R, L, KB, KM, JM, BM, V = 3.5, 1.3e-3, 0.047, 0.047, 3.3e-6, 1e-4, 1.0
TAU, T_STEP = 0.01, 0.5
W_NO_LOAD = KM * V / (R * BM + KM * KM)             # 18.366 rad/s
W_LOADED = (KM * V - R * TAU) / (R * BM + KM * KB)   # 4.689 rad/s

G, E, H0 = 9.81, 0.8, 1.0
T1 = math.sqrt(2 * H0 / G)                 # first bounce
T2 = T1 + 2 * E * math.sqrt(2 * G * H0) / G  # second bounce


@pytest.fixture(scope="module")
def motor_reference():
    """Radau at tight tolerances, restarted at the load step."""
    def rhs(t, x, tau):
        i, w, _ = x
        return [(V - R * i - KB * w) / L, (KM * i - BM * w - tau) / JM, w]

    s1 = solve_ivp(rhs, (0, T_STEP), [0, 0, 0], method="Radau", rtol=1e-12,
                   atol=1e-14, dense_output=True, args=(0.0,))
    s2 = solve_ivp(rhs, (T_STEP, 10.0), s1.y[:, -1], method="Radau", rtol=1e-12,
                   atol=1e-14, dense_output=True, args=(TAU,))

    def ref(t):
        t = np.asarray(t, dtype=float)
        return np.where(t <= T_STEP, s1.sol(np.minimum(t, T_STEP)),
                        s2.sol(np.maximum(t, T_STEP)))
    return ref


def motor_errors(result, ref):
    x = ref(result["time"])
    return {n: float(np.max(np.abs(result[n] - x[k])))
            for k, n in enumerate(["i", "w", "theta"])}


def statistics(log):
    for _, _, msg in log.records:
        m = re.search(r"integrator statistics: steps=(\d+) rejected=(\d+)", msg)
        if m:
            return int(m.group(1)), int(m.group(2))
    raise AssertionError("no integrator statistics logged:\n" + log.text())


# ---------------------------------------------------------------- packaging

@pytest.mark.parametrize("ident", ["DCMotor", "BouncingBall", "SampleCounter", "DivZero"])
def test_fmu_validates(fmus, ident):
    assert fmpy.validation.validate_fmu(str(fmus[ident])) == []
    md = fmpy.read_model_description(str(fmus[ident]))
    assert md.modelExchange.modelIdentifier == md.coSimulation.modelIdentifier == ident


def test_exports_every_fmi2_function(fmus, tmp_path):
    header = (FMI_HEADERS / "fmi2Functions.h").read_text()
    names = set(re.findall(r"FMI2_Export\s+\w+TYPE\s+(fmi2\w+);", header))
    assert len(names) == 44
    shutil.unpack_archive(str(fmus["DCMotor"]), str(tmp_path), "zip")
    lib = ctypes.CDLL(str(tmp_path / "binaries" / "linux64" / "DCMotor.so"))
    missing = sorted(n for n in names if not hasattr(lib, n))
    assert missing == []
    lib.fmi2GetVersion.restype = ctypes.c_char_p
    lib.fmi2GetTypesPlatform.restype = ctypes.c_char_p
    assert lib.fmi2GetVersion() == b"2.0"
    assert lib.fmi2GetTypesPlatform() == b"default"


# ---------------------------------------------------------------- DC motor

@pytest.mark.parametrize("fmi_type", BOTH)
def test_dc_motor_matches_radau_and_closed_form(fmus, motor_reference, fmi_type):
    res = fmpy.simulate_fmu(str(fmus["DCMotor"]), fmi_type=fmi_type,
                            relative_tolerance=1e-8, stop_time=1.0,
                            output_interval=1e-3, output=["i", "w", "theta", "speed", "tauL"])
    err = motor_errors(res, motor_reference)
    # measured: ME 4.7e-8 / 6.1e-7 / 2.5e-9, CS 2.1e-7 / 8.3e-6 / 3.4e-8
    limits = {"i": 2e-6, "w": 5e-5, "theta": 3e-7}
    for name, lim in limits.items():
        assert err[name] < lim, (fmi_type, name, err)

    t = res["time"]
    w_at = lambda tq: float(np.interp(tq, t, res["w"]))
    assert abs(w_at(0.45) - W_NO_LOAD) < 1e-5 * W_NO_LOAD
    assert abs(res["w"][-1] - W_LOADED) < 1e-5 * W_LOADED
    assert np.array_equal(res["speed"], res["w"])
    # the load torque switches exactly at the time event
    assert np.all(res["tauL"][t < T_STEP - 1e-12] == 0.0)
    assert np.all(res["tauL"][t > T_STEP + 1e-12] == TAU)


def test_cs_error_control_follows_tolerance(fmus, motor_reference):
    errs = {}
    for tol in (1e-4, 1e-8):
        res = fmpy.simulate_fmu(str(fmus["DCMotor"]), fmi_type="CoSimulation",
                                relative_tolerance=tol, stop_time=1.0,
                                output_interval=1e-3, output=["i", "w", "theta"])
        errs[tol] = motor_errors(res, motor_reference)["w"]
    # measured 3.2e-3 and 8.3e-6
    assert errs[1e-8] < errs[1e-4] / 100, errs


def test_cs_takes_large_steps_on_stiff_motor(fmus, motor_reference):
    log = LogCollector()
    res = fmpy.simulate_fmu(str(fmus["DCMotor"]), fmi_type="CoSimulation",
                            stop_time=10.0, output_interval=0.5, debug_logging=True,
                            logger=log, output=["i", "w", "theta"])
    steps, rejected = statistics(log)
    # The electrical pole is at -2.5e3 1/s: an explicit method needs
    # h < ~8e-4 s for stability, i.e. > 12000 steps over 10 s.  Measured: 411.
    assert steps < 1500, (steps, rejected)
    err = motor_errors(res, motor_reference)
    assert err["w"] < 1e-6 and err["theta"] < 1e-6, err
    assert abs(res["w"][-1] - W_LOADED) < 1e-6


def test_debug_logging_switch(fmus):
    quiet, chatty = LogCollector(), LogCollector()
    for log, on in ((quiet, False), (chatty, True)):
        fmpy.simulate_fmu(str(fmus["BouncingBall"]), fmi_type="CoSimulation",
                          stop_time=0.5, debug_logging=on, logger=log)
    assert quiet.records == []
    steps, _ = statistics(chatty)
    assert steps > 0


# ---------------------------------------------------------------- state events

@pytest.mark.parametrize("fmi_type", BOTH)
def test_bouncing_ball_bounce_times(fmus, fmi_type):
    res = fmpy.simulate_fmu(str(fmus["BouncingBall"]), fmi_type=fmi_type,
                            stop_time=1.5, output_interval=0.01,
                            output=["h", "v", "n_bounce", "t_bounce"])
    t = res["time"]
    assert res["n_bounce"][-1] == 2
    between = (t > T1 + 0.01) & (t < T2 - 0.01)
    assert np.all(res["n_bounce"][between] == 1)
    # measured |error|: CS ~1e-14 (exact for this quadratic motion), ME ~6e-7
    tol = 2e-6 if fmi_type == "ModelExchange" else 1e-9
    assert np.all(np.abs(res["t_bounce"][between] - T1) < tol)
    assert abs(res["t_bounce"][-1] - T2) < tol
    # flight after the second bounce, from the closed form
    v2 = E * E * math.sqrt(2 * G * H0)
    tt = 1.5 - T2
    assert abs(res["h"][-1] - (v2 * tt - G / 2 * tt * tt)) < 10 * tol
    assert abs(res["v"][-1] - (v2 - G * tt)) < 10 * tol
    assert np.min(res["h"]) > -1e-6


def test_event_indicators_and_lazy_evaluation_me(fmus):
    log = LogCollector()
    fmu = open_fmu(fmus["BouncingBall"], "ModelExchange", log)
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    info = fmu.newDiscreteStates()
    assert info[0] == 0          # no further iteration needed
    fmu.enterContinuousTimeMode()

    def call(getter, n):
        buf = (ctypes.c_double * n)()
        getter(buf, n)
        return list(buf)

    assert call(fmu.getEventIndicators, 1) == [1.0]
    fmu.setContinuousStates((ctypes.c_double * 2)(0.25, -3.0), 2)
    assert call(fmu.getEventIndicators, 1) == [0.25]
    assert call(fmu.getDerivatives, 2) == [-3.0, -G]
    fmu.setReal([4], [1.62])     # g on the Moon
    assert call(fmu.getDerivatives, 2) == [-3.0, -1.62]
    assert call(fmu.getContinuousStates, 2) == [0.25, -3.0]
    fmu.terminate()
    fmu.freeInstance()


# ---------------------------------------------------------------- sample clock

@pytest.mark.parametrize("fmi_type", BOTH)
@pytest.mark.parametrize("interval", [0.01, 0.03])
def test_sample_counter(fmus, fmi_type, interval):
    res = fmpy.simulate_fmu(str(fmus["SampleCounter"]), fmi_type=fmi_type,
                            stop_time=1.05, output_interval=interval,
                            output=["x", "count"])
    t = res["time"]
    assert res["count"][-1] == 10
    assert abs(res["x"][-1] - 5.0) < 1e-9        # 0.1*(0+...+9) + 10*0.05
    off_tick = np.abs(t / 0.1 - np.round(t / 0.1)) > 1e-6
    assert np.array_equal(res["count"][off_tick], np.floor(t[off_tick] / 0.1).astype(int))


@pytest.mark.parametrize("fmi_type", BOTH)
def test_terminate_from_model(fmus, fmi_type):
    res = fmpy.simulate_fmu(str(fmus["SampleCounter"]), fmi_type=fmi_type,
                            stop_time=1.05, output_interval=0.03,
                            start_values={"stop_count": 5}, output=["x", "count"])
    # simulation stops at the 5th tick instead of running to 1.05 s
    assert abs(res["time"][-1] - 0.5) < 1e-9
    # fmpy's ME loop leaves before recording the values after the event
    assert res["count"][-1] == (5 if fmi_type == "CoSimulation" else 4)


# ---------------------------------------------------------------- errors

# fmpy's CVODE callbacks swallow the first exception (printed as unraisable)
@pytest.mark.filterwarnings("ignore::pytest.PytestUnraisableExceptionWarning")
@pytest.mark.parametrize("fmi_type", BOTH)
def test_model_error_raises_with_message(fmus, fmi_type):
    log = LogCollector()
    with pytest.raises(Exception) as excinfo:
        fmpy.simulate_fmu(str(fmus["DivZero"]), fmi_type=fmi_type, stop_time=2.0,
                          output_interval=0.01, logger=log)
    if fmi_type == "CoSimulation":
        assert "failed with status 3" in str(excinfo.value)
        errors = [m for status, _, m in log.records if status == 3]
    else:
        # ME: fmi2GetDerivatives returns fmi2Discard (FMI 2.0, 2.1.3: retry with a smaller
        # step); CVODE does so until its step size vanishes just before t = 1
        errors = [m for status, _, m in log.records if status == 2]
    assert any("division by zero in y = 1/x" in m for m in errors), log.text()
    if fmi_type == "CoSimulation":
        msg = next(m for m in errors if "fmi2DoStep" in m)
        reached = float(re.search(r"reached t = ([-0-9.e+]+)", msg).group(1))
        assert 0.98 <= reached <= 1.0 + 1e-12, msg


def test_invalid_value_reference_is_named(fmus):
    log = LogCollector()
    fmu = open_fmu(fmus["DCMotor"], "CoSimulation", log)
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    with pytest.raises(FMICallException):
        fmu.getReal([1, 4711])
    assert "invalid value reference 4711" in log.text()
    with pytest.raises(FMICallException):
        fmu.setInteger([17], [1])
    assert "invalid value reference 17" in log.text()
    assert fmu.getReal([7, 8]) == [1.0, 3.5]
    fmu.terminate()
    fmu.freeInstance()


def test_unsupported_features_report_errors(fmus):
    log = LogCollector()
    fmu = open_fmu(fmus["DCMotor"], "CoSimulation", log)
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    # (FMU state save and restore is supported: tests/exporter/test_fmu_state.py,
    # directional derivatives: test_directional_derivative.py)
    with pytest.raises(FMICallException):
        fmu.getString([0])
    assert "no String variables" in log.text()
    # the instance is still usable after refused optional calls
    fmu.doStep(0.0, 0.1)
    assert abs(fmu.getReal([1])[0] - W_NO_LOAD) < 1e-3
    fmu.terminate()
    fmu.freeInstance()


def test_reset_restores_start_values(fmus):
    log = LogCollector()
    fmu = open_fmu(fmus["BouncingBall"], "CoSimulation", log)

    def run():
        fmu.setupExperiment(startTime=0.0)
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        t = 0.0
        for _ in range(13):
            fmu.doStep(t, 0.1)
            t += 0.1
        return fmu.getReal([0, 1, 7]) + fmu.getInteger([6])

    first = run()
    assert first[3] == 2 and abs(first[2] - T2) < 1e-9
    fmu.reset()
    assert fmu.getReal([0, 1, 7]) == [1.0, 0.0, 0.0]
    assert fmu.getInteger([6]) == [0]
    assert run() == first
    fmu.terminate()
    fmu.freeInstance()
