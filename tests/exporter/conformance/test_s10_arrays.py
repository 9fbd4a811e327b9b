"""Specification chapter 10 (arrays): 10.1 declarations, 10.3 built-in array functions (size,
fill, zeros, ones, identity, sum, product, min, max, transpose, cross, diagonal, cat), 10.4
constructors and concatenation, 10.5 indexing (subscripts, slices, end, out of range), 10.6
array operators (elementwise, matrix products, equality and assignment). References: NumPy
and closed forms written by hand."""
import numpy as np
import pytest

from conformance_helpers import BOTH, MODELS, at, export, simulate
from pyharness.exporter.errors import ModelError, UnsupportedConstruct

MO = "Arrays.mo"
T = [0.0, 0.25, 0.5, 0.75, 1.0]


def line_of(text, mo=MO):
    """The line of models/<mo> that contains `text` (refusals must name it)."""
    lines = (MODELS / mo).read_text().splitlines()
    hits = [k for k, line in enumerate(lines, 1) if text in line]
    assert len(hits) == 1, (text, hits)
    return hits[0]


def run(cfmu, cls, names, fmi_type, stop=1.0, dt=0.25, **kw):
    return simulate(cfmu(MO, f"Arrays.{cls}"), names, stop=stop, dt=dt, fmi_type=fmi_type,
                    **kw)


def vals(r, t, name, n):
    return np.array([at(r, t, f"{name}[{i}]") for i in range(1, n + 1)])


def mat(r, t, name, n, m):
    return np.array([[at(r, t, f"{name}[{i},{j}]") for j in range(1, m + 1)]
                     for i in range(1, n + 1)])


def refused(tmp_path, cls, marker, kind=UnsupportedConstruct, what="unsupported construct"):
    with pytest.raises(kind) as exc:
        export(MO, f"Arrays.{cls}", tmp_path)
    msg = str(exc.value)
    assert f"{MO}:{line_of(marker)}:" in msg, msg
    assert what in msg, msg
    return msg


# ------------------------------------------------- 10.5: subscripts from parameters
@BOTH
def test_parameter_subscripts_and_their_arithmetic(cfmu, fmi_type):
    r = run(cfmu, "ParameterSubscript", ["y", "z", "w", "u[1]", "u[2]", "v[1]", "v[2]"],
            fmi_type)
    for t in T:
        x = np.array([t, 2 * t, 3 * t])
        j, n = 2, 3
        assert at(r, t, "y") == pytest.approx(x[j - 1], abs=1e-12)
        assert at(r, t, "z") == pytest.approx(x[j], abs=1e-12)
        assert at(r, t, "w") == pytest.approx(x[n - j - 1], abs=1e-12)
        np.testing.assert_allclose(vals(r, t, "u", 2), x[j - 2:j], atol=1e-12)
        np.testing.assert_allclose(vals(r, t, "v", 2), x[[n - 1, j - 1]], atol=1e-12)


def test_subscript_parameter_becomes_a_constant_of_the_fmu(cfmu):
    import fmpy
    md = fmpy.read_model_description(cfmu(MO, "Arrays.ParameterSubscript"))
    j = next(v for v in md.modelVariables if v.name == "j")
    assert (j.causality, j.variability) == ("local", "constant")


@BOTH
def test_parameter_subscript_on_the_left_of_an_equation(cfmu, fmi_type):
    r = run(cfmu, "ParameterSubscriptLeft", ["x[1]", "x[2]", "x[3]"], fmi_type)
    for t in T:
        np.testing.assert_allclose(vals(r, t, "x", 3), [1, t, 3], atol=1e-12)


@BOTH
def test_parameter_subscripts_of_a_matrix(cfmu, fmi_type):
    r = run(cfmu, "ParameterSubscriptMatrix", ["a", "row[1]", "row[2]", "row[3]", "col[1]",
                                               "col[2]"], fmi_type)
    for t in T:
        A = t * np.array([[1, 2, 3], [4, 5, 6]])
        assert at(r, t, "a") == pytest.approx(A[1, 2], abs=1e-12)
        np.testing.assert_allclose(vals(r, t, "row", 3), A[1, :], atol=1e-12)
        np.testing.assert_allclose(vals(r, t, "col", 2), A[:, 0], atol=1e-12)


@BOTH
def test_parameter_and_loop_subscripts_in_an_algorithm(cfmu, fmi_type):
    r = run(cfmu, "ParameterSubscriptAlgorithm", ["y", "z[1]", "z[2]", "z[3]"], fmi_type)
    for t in T:
        x = np.array([t, 2 * t, 3 * t])
        assert at(r, t, "y") == pytest.approx(x[2], abs=1e-12)
        z = np.zeros(3)
        z[1] = 10 * t
        z += x[::-1]
        np.testing.assert_allclose(vals(r, t, "z", 3), z, atol=1e-12)


@BOTH
def test_integer_variable_subscript_in_an_algorithm(cfmu, fmi_type):
    r = run(cfmu, "VariableSubscriptAlgorithm", ["y", "z[1]", "z[2]", "z[3]"], fmi_type,
            dt=0.05)
    for i in range(21):
        t = round(0.05 * i, 10)
        if t == 0.5:
            continue
        k = 1 if t < 0.5 else 3
        assert at(r, t, "y") == pytest.approx(k * t, abs=1e-12), t
        z = np.zeros(3)
        z[k - 1] = 1
        np.testing.assert_array_equal(vals(r, t, "z", 3), z)


def test_time_varying_subscript_in_an_equation_is_refused(tmp_path):
    refused(tmp_path, "VariableSubscriptEquation", "y = x[k]; // refused")


@pytest.mark.parametrize("cls, marker, text", [
    ("SubscriptOutOfRange", "y = x[j]; // out of range", "subscript 4 out of range 1..3"),
    ("SubscriptOutOfRangeAlgorithm", "y := x[j - 2]; // out of range",
     "subscript 0 out of range 1..3"),
    ("SliceOutOfRange", "x[j:j + 1]; // out of range", "subscript 4 out of range 1..3"),
])
def test_subscript_out_of_range_known_at_export(tmp_path, cls, marker, text):
    """10.5 / 10.1.1: an index outside 1..size is an error; with parameters it is known at
    export, so it is reported there with the file and line."""
    refused(tmp_path, cls, marker, ModelError, text)
