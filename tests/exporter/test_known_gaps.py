"""Known exporter gaps: each test states the correct answer and is expected to fail.

strict=True: when the exporter is fixed the test XPASSes and the suite goes red,
so the marker has to be removed (and the test then guards the fix).
"""
import fmpy
import numpy as np
import pytest

from conftest import at, simulate


def _xfail(reason):
    return pytest.mark.xfail(strict=True, reason=reason)


@_xfail("top-level alias y = d.x becomes the state and loses d.x's start value (x(0)=0 not 2)")
def test_output_alias_of_component_state_keeps_start(fmu):
    r = simulate(fmu("Gaps.mo", "Gaps.OutputAlias"), ["d.x", "y"], stop=1.0, dt=0.5)
    np.testing.assert_allclose(r["d.x"], 2*np.exp(-r["time"]), rtol=1e-5)


@_xfail("index reduction drops fixed start values of the load: states start at 0, not r*0.3")
def test_gear_load_initial_conditions(fmu):
    r = simulate(fmu("Gear.mo", "Gear.GearedLoadStart"), ["load.phi", "load.w"], stop=1.0, dt=0.5)
    a_l = 0.5/(0.01 + 2/10**2)/10
    t = r["time"]
    np.testing.assert_allclose(r["load.phi"], 0.3 + 0.5*t + 0.5*a_l*t**2, rtol=1e-6)


@pytest.mark.parametrize("cls", ["Gaps.IfOnState", "Gaps.AlgorithmIfOnState"])
@_xfail("Model Exchange: relation on a state is not switched at the located event (sgn stays -1)")
def test_me_state_event_switches_relation(fmu, cls):
    r = simulate(fmu("Gaps.mo", cls), ["sgn"], stop=1.0, dt=0.25, fmi_type="ModelExchange")
    assert at(r, 0.25, "sgn") == -1 and at(r, 1.0, "sgn") == 1


@pytest.mark.parametrize("cls, name, ref", [
    ("Gaps.IntegerFromRelation", "n", lambda t: float(t > 0.5)),
    ("Gaps.IntegerInAlgorithm", "nPos", lambda t: float(sum(k*t > 1 for k in (1, 2, 3)))),
])
@_xfail("Integer variable assigned outside when: ModelError 'the model has 2 equations for 1 unknowns'")
def test_integer_variable_from_relation(fmu, cls, name, ref):
    r = simulate(fmu("Gaps.mo", cls), [name], stop=1.0, dt=0.2, fmi_type="CoSimulation")
    for t, v in zip(r["time"], r[name]):
        assert v == ref(t), t


@_xfail("Real x[3](each start = 1): only x[1] gets start 1, x[2] and x[3] start at 0")
def test_each_start_on_array(fmu):
    names = ["x[1]", "x[2]", "x[3]"]
    r = simulate(fmu("Gaps.mo", "Gaps.EachStart"), names, stop=1.0, dt=0.5)
    for n in names:
        np.testing.assert_allclose(r[n], np.exp(-r["time"]), rtol=1e-5, err_msg=n)


@_xfail("state fixed by an initial equation is declared initial='exact' start=0 (should be approx/calculated)")
def test_initial_attribute_of_state_set_by_initial_equation(fmu):
    md = fmpy.read_model_description(fmu("Gaps.mo", "Gaps.InitialEquationState"))
    x = next(v for v in md.modelVariables if v.name == "x")
    # FMI 2.0: 'exact' means the start value IS x(0); here x(0) = 2*p = 3
    assert x.initial in ("approx", "calculated") or float(x.start) == 3.0


@_xfail("parameter(fixed=false) with initial equation: ModelError 'initial equations cannot be solved'")
def test_free_parameter_from_initial_equation(fmu):
    r = simulate(fmu("Gaps.mo", "Gaps.FreeParameter"), ["x", "p"], stop=1.0, dt=0.5)
    assert np.isclose(at(r, 0, "p"), 6.0)
    np.testing.assert_allclose(r["x"], 2*np.exp(-6*r["time"]), rtol=1e-5)
