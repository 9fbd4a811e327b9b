"""Ideal gear (index reduction) and implicit 2x2 mechanics M(q)*der(qd) + h = tau."""
import fmpy
import numpy as np
from scipy.integrate import solve_ivp

from exporter_helpers import BOTH, simulate


def test_gear_has_only_independent_states(fmu):
    md = fmpy.read_model_description(fmu("Gear.mo", "Gear.Geared"))
    # motor and load angles/speeds are tied by the gear: 2 states, not 4
    assert len(md.derivatives) == 2


@BOTH
def test_gear_effective_inertia(fmu, fmi_type):
    p = fmu("Gear.mo", "Gear.Geared")
    r = simulate(p, ["load.phi", "load.w", "motor.phi", "motor.w", "load.flange_a.tau"],
                 stop=1.0, dt=0.05, fmi_type=fmi_type)
    t = r["time"]
    tau0, rr, Jm, J = 0.5, 10.0, 0.01, 2.0
    a_m = tau0/(Jm + J/rr**2)          # motor acceleration, effective inertia Jm + J/r^2
    a_l = a_m/rr
    # atol: CVODE at rtol 1e-8 with unit nominals keeps absolute errors near 1e-8 per
    # step, so a few 1e-8 accumulate on the small early angles
    np.testing.assert_allclose(r["load.phi"], 0.5*a_l*t**2, rtol=1e-6, atol=1e-7)
    np.testing.assert_allclose(r["load.w"], a_l*t, rtol=1e-6, atol=1e-8)
    # the motor side is r = 10 times the load side, and so are its absolute errors
    np.testing.assert_allclose(r["motor.phi"], rr*(0.5*a_l*t**2), rtol=1e-6, atol=1e-6)
    np.testing.assert_allclose(r["motor.w"], rr*(a_l*t), rtol=1e-6, atol=1e-6)
    # the gear transmits J*a_l to the load
    np.testing.assert_allclose(r["load.flange_a.tau"], J*a_l, rtol=1e-6)


def _pendulum_rhs(t, y, m1=1, m2=0.5, l1=1, l2=0.7, g=9.81, b=0.1):
    q1, q2, w1, w2 = y
    c, s = np.cos(q1 - q2), np.sin(q1 - q2)
    M = np.array([[(m1 + m2)*l1**2, m2*l1*l2*c], [m2*l1*l2*c, m2*l2**2]])
    h = np.array([m2*l1*l2*s*w2**2 + (m1 + m2)*g*l1*np.sin(q1),
                  -m2*l1*l2*s*w1**2 + m2*g*l2*np.sin(q2)])
    tau = -b*np.array([w1, w2])
    return [w1, w2, *np.linalg.solve(M, tau - h)]


@BOTH
def test_double_pendulum_implicit_mass_matrix(fmu, fmi_type):
    p = fmu("Pendulum.mo", "DoublePendulum")
    names = ["q[1]", "q[2]", "qd[1]", "qd[2]"]
    r = simulate(p, names, stop=3.0, dt=0.01, fmi_type=fmi_type)
    ref = solve_ivp(_pendulum_rhs, (0, 3), [0.5, -0.3, 0.0, 0.2], t_eval=r["time"],
                    method="DOP853", rtol=1e-11, atol=1e-12)
    for k, n in enumerate(names):
        np.testing.assert_allclose(r[n], ref.y[k], atol=2e-4, err_msg=n)
