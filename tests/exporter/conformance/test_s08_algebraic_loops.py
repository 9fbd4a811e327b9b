"""Specification section 8.1/8.3.1 (equations are acausal: "there is no order between the
equations ... they can be solved separately"; an equality equation may determine any of its
variables): a derivative given only implicitly, a cubic solved for its unknown and a linear
system in two derivatives are solved at every evaluation, to the accuracy the simulation asks
for, in Model Exchange (where the importer's solver differentiates the derivatives
numerically) as in Co-Simulation. An algebraic block that has no solution is an error that
names the time and the block; it never yields an unconverged value. References: scipy
solve_ivp (Radau, tight tolerances) on the same equations written by hand, the implicit parts
solved with brentq; the closed-form fold of y^2 + 0.2 sin(y)."""
import re

import fmpy
import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.optimize import brentq, minimize_scalar

from conformance_helpers import BOTH, simulate

MO = "AlgebraicLoops.mo"


def implicit_dae_rhs(t, x, a=0.5):
    x1, x2, x3 = x
    y = brentq(lambda y: y**3 + y - x1, -10, 10, xtol=1e-15, rtol=1e-15)
    # der(x1) + 0.5 der(x2) = -x1 + 0.2 y ;  0.4 der(x1) + der(x2) = -2 x2 + cos(3 t)
    d1, d2 = np.linalg.solve([[1.0, 0.5], [0.4, 1.0]], [-x1 + 0.2 * y, -2 * x2 + np.cos(3 * t)])
    # d + a sin(d) = 1 - x3 - 0.5 x1, the left side increasing in d: one root
    d3 = brentq(lambda d: d + a * np.sin(d) - (1 - x3 - 0.5 * x1), -10, 10,
                xtol=1e-15, rtol=1e-15)
    return [d1, d2, d3]


@pytest.fixture(scope="module")
def dae_reference():
    t = np.linspace(0.0, 5.0, 501)
    sol = solve_ivp(implicit_dae_rhs, (0.0, 5.0), [1.0, 0.0, 0.0], method="Radau",
                    rtol=1e-12, atol=1e-12, t_eval=t)
    assert sol.success
    return t, sol.y


@BOTH
@pytest.mark.parametrize("rtol", [1e-6, 1e-8])
def test_implicit_dae_follows_the_reference(cfmu, dae_reference, fmi_type, rtol):
    t, ref = dae_reference
    r = simulate(cfmu(MO, "AlgebraicLoops.ImplicitDAE"), ["x1", "x2", "x3", "y"], stop=5.0,
                 dt=0.01, fmi_type=fmi_type, relative_tolerance=rtol)
    # measured: ME (CVODE) ~3e-5 at 1e-6 and ~2e-7 at 1e-8, CS ~8e-7 and ~1e-8; before the
    # Newton solver converged on its step the ME run at 1e-8 drifted by 0.2
    tol = 300 * rtol if fmi_type == "ModelExchange" else 30 * rtol
    for i, name in enumerate(["x1", "x2", "x3"]):
        err = np.max(np.abs(np.interp(t, r["time"], r[name]) - ref[i]))
        assert err < tol, (name, err)
    # the cubic holds at every output point, to the solver's accuracy
    assert np.max(np.abs(r["y"]**3 + r["y"] - r["x1"])) < 1e-9


def fold_time():
    """y^2 + 0.2 sin(y) = 1 - time has a real root only while 1 - time >= min_y(...)."""
    m = minimize_scalar(lambda y: y * y + 0.2 * np.sin(y), bracket=(-1.0, 0.0), tol=1e-12)
    return 1.0 - m.fun


class Log:
    def __init__(self):
        self.records = []

    def __call__(self, env, name, status, category, message, *args):
        msg = message.decode() if isinstance(message, bytes) else str(message)
        self.records.append((status, msg))


@pytest.mark.filterwarnings("ignore::pytest.PytestUnraisableExceptionWarning")
def test_block_without_solution_fails_the_step_cs(cfmu):
    """CS: the step is retried shorter and shorter up to the fold, then fmi2DoStep fails
    with the time reached and the block (its unknowns and file:line)."""
    tc = fold_time()
    log = Log()
    with pytest.raises(Exception, match="fmi2DoStep failed with status 3"):
        fmpy.simulate_fmu(cfmu(MO, "AlgebraicLoops.LosesSolution"), fmi_type="CoSimulation",
                          stop_time=2.0, output_interval=0.01, logger=log)
    msg = next(m for s, m in log.records if s == 3 and "fmi2DoStep" in m)
    assert "no solution found for y (AlgebraicLoops.mo:" in msg, msg
    reached = float(re.search(r"reached t = ([-0-9.e+]+)", msg).group(1))
    assert tc - 1e-6 <= reached <= tc + 1e-9, (reached, tc)


@pytest.mark.filterwarnings("ignore::pytest.PytestUnraisableExceptionWarning")
def test_block_without_solution_is_reported_me(cfmu):
    """ME: fmi2GetDerivatives reports the block (fmi2Discard: the importer may retry with a
    smaller step) and hands out no stale derivatives; the simulation does not pass the fold."""
    tc = fold_time()
    log = Log()
    with pytest.raises(Exception):
        fmpy.simulate_fmu(cfmu(MO, "AlgebraicLoops.LosesSolution"), fmi_type="ModelExchange",
                          stop_time=2.0, output_interval=0.01, logger=log)
    msgs = [m for s, m in log.records if s >= 2 and "no solution found for y" in m]
    assert msgs and "AlgebraicLoops.mo:" in msgs[0], log.records
    t_fail = float(re.search(r"model error at t = ([-0-9.e+]+)", msgs[0]).group(1))
    assert t_fail > tc - 1e-9, (t_fail, tc)


@BOTH
def test_solution_up_to_the_fold(cfmu, fmi_type):
    """Before the fold the block is solved on the branch it started on: y(t) from brentq."""
    r = simulate(cfmu(MO, "AlgebraicLoops.LosesSolution"), ["x", "y"], stop=0.9, dt=0.05,
                 fmi_type=fmi_type)
    for t, y in zip(r["time"], r["y"]):
        ref = brentq(lambda v: v * v + 0.2 * np.sin(v) - (1 - t), -0.0995, 2.0, xtol=1e-15)
        assert y == pytest.approx(ref, abs=1e-9), t
