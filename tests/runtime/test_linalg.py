"""rt_solve_linear / rt_solve_nonlinear (linalg.c), called through ctypes."""
import ctypes
import subprocess

import numpy as np
import pytest

from runtime_fmu_helper import RUNTIME_DIR

RESIDUAL = ctypes.CFUNCTYPE(ctypes.c_int, ctypes.c_void_p,
                            ctypes.POINTER(ctypes.c_double), ctypes.POINTER(ctypes.c_double))


@pytest.fixture(scope="module")
def lib(tmp_path_factory):
    so = tmp_path_factory.mktemp("linalg") / "linalg.so"
    subprocess.run(["gcc", "-shared", "-fPIC", "-O2", "-Wall", "-Werror",
                    f"-I{RUNTIME_DIR}", str(RUNTIME_DIR / "linalg.c"), "-lm", "-o", str(so)],
                   check=True)
    lib = ctypes.CDLL(str(so))
    dp = ctypes.POINTER(ctypes.c_double)
    lib.rt_solve_linear.argtypes = [ctypes.c_int, dp, dp]
    lib.rt_solve_nonlinear.argtypes = [ctypes.c_int, dp, RESIDUAL, ctypes.c_void_p,
                                       ctypes.c_double, ctypes.c_int]
    return lib


def solve_linear(lib, A, b):
    A = np.ascontiguousarray(A, dtype=float).copy()
    x = np.ascontiguousarray(b, dtype=float).copy()
    dp = ctypes.POINTER(ctypes.c_double)
    rc = lib.rt_solve_linear(len(x), A.ctypes.data_as(dp), x.ctypes.data_as(dp))
    return rc, x


def test_linear_needs_pivoting(lib):
    A = np.array([[0.0, 2.0, 1.0], [1.0, -1.0, 0.0], [3.0, 0.0, 4.0]])
    b = np.array([3.0, 0.0, 7.0])
    rc, x = solve_linear(lib, A, b)
    assert rc == 0
    assert np.allclose(x, np.linalg.solve(A, b), rtol=1e-14, atol=1e-14)


def test_linear_badly_scaled_random(lib):
    rng = np.random.default_rng(1)
    A = rng.standard_normal((12, 12)) * np.logspace(-6, 3, 12)[:, None]
    b = rng.standard_normal(12)
    rc, x = solve_linear(lib, A, b)
    assert rc == 0
    ref = np.linalg.solve(A, b)
    assert np.max(np.abs(x - ref)) < 1e-9 * np.max(np.abs(ref))


def test_linear_singular(lib):
    A = np.array([[1.0, 2.0], [2.0, 4.0]])
    rc, _ = solve_linear(lib, A, [1.0, 2.0])
    assert rc == 1


def solve_nonlinear(lib, f, x0, tol=1e-12, max_iter=50):
    n = len(x0)
    x = (ctypes.c_double * n)(*x0)

    @RESIDUAL
    def residual(ctx, xp, F):
        try:
            vals = f([xp[i] for i in range(n)])
        except ZeroDivisionError:
            return 1
        for i, v in enumerate(vals):
            F[i] = v
        return 0

    rc = lib.rt_solve_nonlinear(n, x, residual, None, tol, max_iter)
    return rc, list(x)


def test_nonlinear_converges(lib):
    # circle x^2 + y^2 = 4 meets hyperbola x*y = 1
    rc, (x, y) = solve_nonlinear(lib, lambda v: [v[0]**2 + v[1]**2 - 4, v[0] * v[1] - 1], [2.0, 0.3])
    assert rc == 0
    assert abs(x * x + y * y - 4) < 1e-12 and abs(x * y - 1) < 1e-12
    assert x > y > 0


def test_nonlinear_damping_from_far_start(lib):
    # undamped Newton on atan overshoots and diverges from |x0| > 1.39
    rc, (x,) = solve_nonlinear(lib, lambda v: [np.arctan(v[0] - 0.5)], [10.0])
    assert rc == 0
    assert abs(x - 0.5) < 1e-10


def test_nonlinear_reports_failure(lib):
    rc, _ = solve_nonlinear(lib, lambda v: [v[0] ** 2 + 1.0], [0.7])
    assert rc != 0
    rc, _ = solve_nonlinear(lib, lambda v: [1.0 / 0.0], [1.0])
    assert rc != 0


CUBIC_ROOT = 0.6823278038280193          # real root of y^3 + y = 1


def test_nonlinear_solution_does_not_depend_on_the_start_guess(lib):
    # a start guess already within the tolerance must still be improved to roundoff:
    # otherwise the solution is a staircase function of the block's inputs, and an
    # importer's difference-quotient Jacobian of the derivatives sees garbage
    sols = []
    for x0 in (CUBIC_ROOT + 1e-11, CUBIC_ROOT - 3e-12, 0.5, 2.0):
        rc, (y,) = solve_nonlinear(lib, lambda v: [v[0]**3 + v[0] - 1.0], [x0], tol=1e-10)
        assert rc == 0
        sols.append(y)
    assert max(sols) - min(sols) <= 2 * np.spacing(CUBIC_ROOT), sols
    assert abs(sols[0] - CUBIC_ROOT) <= 2 * np.spacing(CUBIC_ROOT)


def test_nonlinear_convergence_independent_of_residual_scale(lib):
    # |F| <= tol would accept the start guess of a residual scaled by 1e-12
    for scale in (1e-12, 1.0, 1e12):
        rc, (y,) = solve_nonlinear(lib, lambda v: [scale * (v[0]**3 + v[0] - 1.0)], [0.5],
                                   tol=1e-10)
        assert rc == 0
        assert abs(y - CUBIC_ROOT) < 1e-14, scale


def test_nonlinear_failure_restores_the_start_guess(lib):
    # no real root: the residual sees the start guess last, so the model's variables are
    # left where the caller's last solution was, not at the last trial point
    seen = []

    def f(v):
        seen.append(v[0])
        return [v[0] ** 2 + 1.0]

    rc, (x,) = solve_nonlinear(lib, f, [0.7], max_iter=5)
    assert rc != 0
    assert x == 0.7 and seen[-1] == 0.7
