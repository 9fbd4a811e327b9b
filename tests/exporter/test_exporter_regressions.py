"""Regression guards for exporter bugs found by the construct tests, now fixed.

Each test states the correct answer from a closed form; each model is minimal.
"""
import fmpy
import numpy as np
import pytest

from exporter_helpers import at, simulate


def test_output_alias_of_component_state_keeps_start(fmu):
    r = simulate(fmu("Gaps.mo", "Gaps.OutputAlias"), ["d.x", "y"], stop=1.0, dt=0.5)
    np.testing.assert_allclose(r["d.x"], 2*np.exp(-r["time"]), rtol=1e-5)


def test_gear_load_initial_conditions(fmu):
    r = simulate(fmu("Gear.mo", "Gear.GearedLoadStart"), ["load.phi", "load.w"], stop=1.0, dt=0.5)
    a_l = 0.5/(0.01 + 2/10**2)/10
    t = r["time"]
    np.testing.assert_allclose(r["load.phi"], 0.3 + 0.5*t + 0.5*a_l*t**2, rtol=1e-6)


@pytest.mark.parametrize("cls", ["Gaps.IfOnState", "Gaps.AlgorithmIfOnState"])
def test_me_state_event_switches_relation(fmu, cls):
    r = simulate(fmu("Gaps.mo", cls), ["sgn"], stop=1.0, dt=0.25, fmi_type="ModelExchange")
    assert at(r, 0.25, "sgn") == -1 and at(r, 1.0, "sgn") == 1


@pytest.mark.parametrize("cls, name, ref", [
    ("Gaps.IntegerFromRelation", "n", lambda t: float(t > 0.5)),
    ("Gaps.IntegerInAlgorithm", "nPos", lambda t: float(sum(k*t > 1 for k in (1, 2, 3)))),
])
def test_integer_variable_from_relation(fmu, cls, name, ref):
    r = simulate(fmu("Gaps.mo", cls), [name], stop=1.0, dt=0.2, fmi_type="CoSimulation")
    for t, v in zip(r["time"], r[name]):
        assert v == ref(t), t


def test_each_start_on_array(fmu):
    names = ["x[1]", "x[2]", "x[3]"]
    r = simulate(fmu("Gaps.mo", "Gaps.EachStart"), names, stop=1.0, dt=0.5)
    for n in names:
        np.testing.assert_allclose(r[n], np.exp(-r["time"]), rtol=1e-5, err_msg=n)


def test_initial_attribute_of_state_set_by_initial_equation(fmu):
    md = fmpy.read_model_description(fmu("Gaps.mo", "Gaps.InitialEquationState"))
    x = next(v for v in md.modelVariables if v.name == "x")
    # FMI 2.0: 'exact' means the start value IS x(0); here x(0) = 2*p = 3
    assert x.initial in ("approx", "calculated") or float(x.start) == 3.0


def test_free_parameter_from_initial_equation(fmu):
    r = simulate(fmu("Gaps.mo", "Gaps.FreeParameter"), ["x", "p"], stop=1.0, dt=0.5)
    assert np.isclose(at(r, 0, "p"), 6.0)
    np.testing.assert_allclose(r["x"], 2*np.exp(-6*r["time"]), rtol=1e-5)


@pytest.mark.parametrize("cls", ["WhenCalls.TupleInWhenEquation", "WhenCalls.CallInWhenStatement"])
def test_function_call_inside_when_clause(fmu, cls):
    # each tick t_k = 0, 0.1, ..., 1.0 subtracts 0.1*x(t_k) = 0.1*exp(-t_k) from W
    r = simulate(fmu("WhenCalls.mo", cls), ["W[1,1]", "W[2,2]", "bb"], stop=1.0, dt=0.1,
                 fmi_type="CoSimulation")
    tk = np.arange(0, 1.0 + 1e-9, 0.1)
    assert r["W[1,1]"][-1] == pytest.approx(1 - 0.1*np.exp(-tk).sum(), rel=1e-6)
    assert r["W[2,2]"][-1] == pytest.approx(r["W[1,1]"][-1], rel=1e-12)
    assert r["bb"][-1] == pytest.approx(np.exp(-1.0), rel=1e-6)
