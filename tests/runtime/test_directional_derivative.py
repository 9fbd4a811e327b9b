"""fmi2GetDirectionalDerivative (FMI 2.0, 2.1.9) of the runtime.

References: the DC motor's state matrix written out by hand from its equations
(tests/runtime/models/dcmotor.c), and, for the nonlinear arm of the PD scenario,
central differences taken from outside the FMU (fmi2SetContinuousStates and
fmi2GetDerivatives through fmpy), column by column.
"""
import ctypes
from pathlib import Path

import fmpy
import numpy as np
import pytest
from fmpy.fmi1 import FMICallException

from runtime_fmu_helper import LogCollector, open_fmu

REPO = Path(__file__).resolve().parents[2]
# DCMotor defaults (conftest.py)
R, L, KB, KM, JM, BM = 3.5, 1.3e-3, 0.047, 0.047, 3.3e-6, 1e-4
A_MOTOR = np.array([[-R / L, -KB / L, 0.0],
                    [KM / JM, -BM / JM, 0.0],
                    [0.0, 1.0, 0.0]])


def _set_states(fmu, x):
    fmu.setContinuousStates((ctypes.c_double * len(x))(*x), len(x))


def _get(fmu, getter, n):
    buf = (ctypes.c_double * n)()
    getattr(fmu, getter)(buf, n)
    return np.array(buf[:])


def _me_after_init(path, log):
    fmu = open_fmu(path, "ModelExchange", log)
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    fmu.newDiscreteStates()
    fmu.enterContinuousTimeMode()
    return fmu


@pytest.mark.parametrize("fmi_type", ["ModelExchange", "CoSimulation"])
def test_dc_motor_matches_its_state_matrix(fmus, fmi_type):
    log = LogCollector()
    if fmi_type == "ModelExchange":
        fmu = _me_after_init(fmus["DCMotor"], log)
        _set_states(fmu, [0.3, 12.0, 2.0])
    else:
        fmu = open_fmu(fmus["DCMotor"], "CoSimulation", log)
        fmu.setupExperiment(startTime=0.0)
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        fmu.doStep(0.0, 0.1)
    for v in ([1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [0.5, -2.0, 3.0]):
        got = np.array(fmu.getDirectionalDerivative([3, 4, 5], [0, 1, 2], v))
        ref = A_MOTOR @ np.array(v)
        assert np.allclose(got, ref, rtol=1e-7, atol=1e-9 * np.abs(A_MOTOR).max()), (v, got)
    # the output speed = w: d speed / d w = 1, d speed / d i = 0
    assert fmu.getDirectionalDerivative([16], [1], [1.0])[0] == pytest.approx(1.0, rel=1e-9)
    assert fmu.getDirectionalDerivative([16], [0], [1.0])[0] == pytest.approx(0.0, abs=1e-9)
    # the instance is where it was: derivatives unchanged by the differences
    if fmi_type == "ModelExchange":
        d = _get(fmu, "getDerivatives", 3)
        assert np.allclose(d, A_MOTOR @ [0.3, 12.0, 2.0] + [1.0 / L, 0.0, 0.0], rtol=1e-12)
    fmu.terminate()
    fmu.freeInstance()


def test_refused_before_initialization_with_a_message(fmus):
    log = LogCollector()
    fmu = open_fmu(fmus["DCMotor"], "ModelExchange", log)
    with pytest.raises(FMICallException):
        fmu.getDirectionalDerivative([3], [0], [1.0])
    assert "fmi2GetDirectionalDerivative" in log.text()
    with pytest.raises(FMICallException):
        fmu.setupExperiment(startTime=0.0)
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        fmu.getDirectionalDerivative([3], [999], [1.0])
    assert "invalid value reference 999" in log.text()
    fmu.freeInstance()


def test_arm_jacobian_matches_outside_central_differences():
    path = REPO / "fmus" / "ArmTracking_Scenarios_ArmPD.fmu"
    if not path.is_file():
        pytest.skip("fmus/ArmTracking_Scenarios_ArmPD.fmu not built (run `make fmus`)")
    md = fmpy.read_model_description(str(path))
    xvr = [d.variable.derivative.valueReference for d in md.derivatives]
    dvr = [d.variable.valueReference for d in md.derivatives]
    n = len(xvr)
    log = LogCollector()
    fmu = _me_after_init(str(path), log)
    fmu.setTime(0.7)
    x0 = _get(fmu, "getContinuousStates", n) + np.linspace(0.1, 0.6, n)
    _set_states(fmu, list(x0))
    J = np.column_stack([fmu.getDirectionalDerivative(dvr, xvr, list(np.eye(n)[j]))
                         for j in range(n)])
    ref = np.empty((n, n))
    for j in range(n):
        h = 1e-6 * max(1.0, abs(x0[j]))
        xp, xm = x0.copy(), x0.copy()
        xp[j] += h
        xm[j] -= h
        _set_states(fmu, list(xp))
        fp = _get(fmu, "getDerivatives", n)
        _set_states(fmu, list(xm))
        fm = _get(fmu, "getDerivatives", n)
        ref[:, j] = (fp - fm) / (2 * h)
    scale = np.abs(ref).max()
    assert np.abs(ref).max() > 0
    assert np.allclose(J, ref, rtol=1e-5, atol=1e-7 * scale), np.abs(J - ref).max() / scale
    fmu.terminate()
    fmu.freeInstance()
