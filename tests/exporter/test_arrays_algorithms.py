"""Arrays and matrix algebra; algorithm sections, for/if, user functions with arrays."""
import numpy as np

from exporter_helpers import BOTH, simulate

W = np.array([[1., 2], [3, 4], [5, 6]])
V = np.array([1., -1])


def test_matrix_algebra_exact(fmu):
    p = fmu("Arrays.mo", "Arrays")
    shapes = {"Wv": (3,), "WtW": (2, 2), "Wt": (2, 3), "F": (2, 3), "Z": (2, 2), "O": (3,),
              "I3": (3, 3), "xv": (3,)}
    names = ["s", "sI", "x"] + [f"{n}[{','.join(str(i + 1) for i in idx)}]"
                                for n, sh in shapes.items() for idx in np.ndindex(sh)]
    r = simulate(p, names, stop=1.0, dt=0.5)

    def arr(n, k):
        out = np.empty(shapes[n])
        for idx in np.ndindex(shapes[n]):
            out[idx] = r[f"{n}[{','.join(str(i + 1) for i in idx)}]"][k]
        return out
    for k in range(len(r["time"])):
        x = r["x"][k]
        assert np.array_equal(arr("Wv", k), W @ V)
        assert np.array_equal(arr("WtW", k), W.T @ W)
        assert np.array_equal(arr("Wt", k), W.T)
        assert np.array_equal(arr("F", k), np.full((2, 3), 2.5))
        assert np.array_equal(arr("Z", k), 3*np.eye(2))
        assert np.array_equal(arr("I3", k), np.eye(3))
        np.testing.assert_allclose(arr("O", k), np.ones(3)*x, rtol=1e-14)
        np.testing.assert_allclose(arr("xv", k), x*(W @ V), rtol=1e-14)
        assert r["s"][k] == W.sum() and r["sI"][k] == 6
    np.testing.assert_allclose(r["x"], np.exp(-r["time"]), rtol=1e-6)


def test_functions_with_array_arguments(fmu):
    p = fmu("Algorithms.mo", "Algorithms.UseFunctions")
    names = ["x", "cs", "r", "phi"] + [f"C[{i},{j}]" for i in (1, 2) for j in (1, 2)]
    r = simulate(p, names, stop=1.0, dt=0.1)
    A = np.array([[1., 2, 3], [4, 5, 6]])
    B = np.array([[1., -1], [0, 2], [3, 1]])
    for k, t in enumerate(r["time"]):
        C = A @ (B*t)       # the function multiplies by loops; numpy is the reference
        for i in range(2):
            for j in range(2):
                assert np.isclose(r[f"C[{i + 1},{j + 1}]"][k], C[i, j], rtol=1e-6, atol=1e-9)
        u = np.array([-3*t, t, 5*t])
        assert np.isclose(r["cs"][k], np.clip(u, -1, 2).sum(), rtol=1e-6, atol=1e-9)
        assert np.isclose(r["r"][k], np.hypot(1 + t, 2*t), rtol=1e-6)
        assert np.isclose(r["phi"][k], np.arctan2(2*t, 1 + t), rtol=1e-6, atol=1e-9)


@BOTH
def test_model_algorithm_for_and_if(fmu, fmi_type):
    p = fmu("Algorithms.mo", "Algorithms.ModelAlgorithm")
    r = simulate(p, ["x", "acc", "sgn", "sq"], stop=1.0, dt=0.05, fmi_type=fmi_type)
    t = r["time"]
    np.testing.assert_allclose(r["acc"], 10*t, rtol=1e-6, atol=1e-9)
    np.testing.assert_allclose(r["sq"], 13*t, rtol=1e-6, atol=1e-9)
    mid = ~np.isclose(t, 0.5)
    np.testing.assert_array_equal(r["sgn"][mid], np.where(t[mid] > 0.5, 1.0, -1.0))
