"""der() of non-state expressions (Appendix C style)."""
import numpy as np
from scipy.integrate import solve_ivp

from exporter_helpers import simulate


def test_der_of_nonstate_expression(fmu):
    p = fmu("DerNonState.mo", "DerNonState.DerOfExpr")
    r = simulate(p, ["x", "y", "z", "z2"], stop=2.0, dt=0.05)
    t = r["time"]
    ref = solve_ivp(lambda t, x: 1 + 0.5*np.cos(t), (0, 2), [0.3], t_eval=t, rtol=1e-11, atol=1e-12)
    np.testing.assert_allclose(r["x"], ref.y[0], atol=1e-6)
    # z = der(sin(x)) = cos(x)*der(x)
    xd, xdd = 1 + 0.5*np.cos(t), -0.5*np.sin(t)
    np.testing.assert_allclose(r["z"], np.cos(ref.y[0])*xd, atol=1e-6)
    # der(der(sin(x))) = -sin(x)*xd^2 + cos(x)*xdd
    np.testing.assert_allclose(r["z2"], -np.sin(ref.y[0])*xd**2 + np.cos(ref.y[0])*xdd, atol=1e-6)


def test_second_derivative(fmu):
    p = fmu("DerNonState.mo", "DerNonState.SecondDer")
    r = simulate(p, ["th", "w", "a", "tau"], stop=2.0, dt=0.05)
    t = r["time"]
    np.testing.assert_allclose(r["w"], np.cos(2*t), atol=1e-9)
    np.testing.assert_allclose(r["a"], -2*np.sin(2*t), atol=1e-9)
    np.testing.assert_allclose(r["tau"], -4*np.sin(2*t), atol=1e-9)
