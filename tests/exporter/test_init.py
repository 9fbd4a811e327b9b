"""Start values, fixed, initial equations."""
import numpy as np

from exporter_helpers import BOTH, at, simulate


@BOTH
def test_steady_state_initial_equation(fmu, fmi_type):
    p = fmu("Init.mo", "Init.SteadyState")
    r = simulate(p, ["x", "y", "der(x)"], stop=1.0, dt=0.1, fmi_type=fmi_type)
    # der(x) = 0 at t=0 with y(0)=1: x0 = (u + k*y0)/a
    assert np.isclose(at(r, 0, "x"), (3 + 0.5)/2, rtol=1e-10)
    assert abs(at(r, 0, "der(x)")) < 1e-10
    # closed form afterwards: x = u/a + k/(a-1) e^-t + C e^-at
    t = r["time"]
    C = 1.75 - 1.5 - 0.5
    np.testing.assert_allclose(r["x"], 1.5 + 0.5*np.exp(-t) + C*np.exp(-2*t), atol=1e-6)


@BOTH
def test_steady_state_follows_parameter(fmu, fmi_type):
    p = fmu("Init.mo", "Init.SteadyState")
    r = simulate(p, ["x"], stop=0.1, dt=0.1, fmi_type=fmi_type, start_values={"a": 4.0})
    assert np.isclose(at(r, 0, "x"), 3.5/4, rtol=1e-10)


@BOTH
def test_initial_equation_from_parameter(fmu, fmi_type):
    p = fmu("Init.mo", "Init.FromParameter")
    r = simulate(p, ["x"], stop=1.0, dt=0.1, fmi_type=fmi_type)
    np.testing.assert_allclose(r["x"], 3*np.exp(-r["time"]), rtol=1e-5)
    r = simulate(p, ["x"], stop=0.1, dt=0.1, fmi_type=fmi_type, start_values={"p": 2.0})
    assert np.isclose(at(r, 0, "x"), 4.0, rtol=1e-12)


def test_start_and_fixed(fmu):
    p = fmu("Init.mo", "Init.StartFixed")
    r = simulate(p, ["x", "z"], stop=1.0, dt=0.1)
    # x: fixed start 3; z: start 7 is only a guess, the initial equation z = x + 1 wins
    np.testing.assert_allclose(r["x"], 3*np.exp(-r["time"]), rtol=1e-5)
    np.testing.assert_allclose(r["z"], 4.0, rtol=1e-12)
