"""Specification chapter 10 (arrays): 10.1 declarations, 10.3 built-in array functions (size,
fill, zeros, ones, identity, sum, product, min, max, transpose, cross, diagonal, cat), 10.4
constructors and concatenation, 10.5 indexing (subscripts, slices, end, out of range), 10.6
array operators (elementwise, matrix products, equality and assignment). References: NumPy
and closed forms written by hand."""
import numpy as np
import pytest

from conformance_helpers import BOTH, MODELS, assert_refused, at, export, line_in, simulate, vals
from pyharness.exporter.errors import ModelError, UnsupportedConstruct

MO = "Arrays.mo"
T = [0.0, 0.25, 0.5, 0.75, 1.0]


def line_of(text, mo=MO):
    return line_in(mo, text)


def run(cfmu, cls, names, fmi_type, stop=1.0, dt=0.25, **kw):
    return simulate(cfmu(MO, f"Arrays.{cls}"), names, stop=stop, dt=dt, fmi_type=fmi_type,
                    **kw)



def mat(r, t, name, n, m):
    return np.array([[at(r, t, f"{name}[{i},{j}]") for j in range(1, m + 1)]
                     for i in range(1, n + 1)])


def refused(tmp_path, cls, marker, kind=UnsupportedConstruct, what="unsupported construct"):
    return assert_refused(tmp_path, MO, f"Arrays.{cls}", marker, kind, what)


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


# ------------------------------------------------------------ 10.1 declarations
@BOTH
def test_declaration_form_1(cfmu, fmi_type):
    r = run(cfmu, "DeclarationForm1", ["A[2,3]", "B[1,2]"], fmi_type)
    for t in T:
        assert at(r, t, "A[2,3]") == pytest.approx(6 * t, abs=1e-12)
        assert at(r, t, "B[1,2]") == pytest.approx(2 * t, abs=1e-12)


@BOTH
def test_array_type_dimensions_follow_the_component(cfmu, fmi_type):
    r = run(cfmu, "ArrayType", ["v[3]", "w[2,1]", "w[1,3]"], fmi_type)
    for t in T:
        assert at(r, t, "v[3]") == pytest.approx(3 * t, abs=1e-12)
        assert at(r, t, "w[2,1]") == pytest.approx(4 * t, abs=1e-12)
        assert at(r, t, "w[1,3]") == pytest.approx(3 * t, abs=1e-12)


@BOTH
def test_empty_arrays(cfmu, fmi_type):
    """10.7: sum of an empty array is 0, product 1, size 0."""
    r = run(cfmu, "EmptyArray", ["s", "p", "k"], fmi_type)
    for t in T:
        assert at(r, t, "s") == pytest.approx(t, abs=1e-12)
        assert at(r, t, "p") == pytest.approx(1 + t, abs=1e-12)
        assert at(r, t, "k") == 0


# ---------------------------------------------------------- 10.4 constructors
@BOTH
def test_array_constructors_and_iterators(cfmu, fmi_type):
    r = run(cfmu, "Constructors", [f"v[{i}]" for i in (1, 2, 3)] +
            [f"M[{i},{j}]" for i in (1, 2) for j in (1, 2)] + [f"c[{i}]" for i in range(1, 5)] +
            [f"d[{i}]" for i in (1, 2, 3)] + [f"e[{i}]" for i in range(1, 5)], fmi_type)
    for t in T:
        np.testing.assert_allclose(vals(r, t, "v", 3), np.array([1, 2, 3]) * t, atol=1e-12)
        np.testing.assert_allclose(mat(r, t, "M", 2, 2), np.array([[1, 2], [3, 4]]) * t,
                                   atol=1e-12)
        np.testing.assert_allclose(vals(r, t, "c", 4), np.arange(1, 5) ** 2 * t, atol=1e-12)
        np.testing.assert_allclose(vals(r, t, "d", 3), 2 * np.array([1.5, -1, 4]) * t,
                                   atol=1e-12)
        np.testing.assert_allclose(vals(r, t, "e", 4), np.array([1.0, 2.5, 4.0, 5.5]) * t,
                                   atol=1e-12)


def test_constructor_with_several_iterators_is_refused(tmp_path):
    refused(tmp_path, "SeveralIterators", "// several iterators")


@BOTH
def test_ranges(cfmu, fmi_type):
    names = ([f"a[{i}]" for i in range(1, 6)] + [f"b[{i}]" for i in range(1, 5)] +
             [f"c[{i}]" for i in range(1, 6)] + [f"d[{i}]" for i in (1, 2, 3)] + ["n"])
    r = run(cfmu, "Ranges", names, fmi_type)
    for t in T:
        np.testing.assert_allclose(vals(r, t, "a", 5), np.arange(1, 6) * t, atol=1e-12)
        np.testing.assert_allclose(vals(r, t, "b", 4), np.arange(1, 8, 2) * t, atol=1e-12)
        np.testing.assert_allclose(vals(r, t, "c", 5), np.arange(5, 0, -1) * t, atol=1e-12)
        np.testing.assert_allclose(vals(r, t, "d", 3), np.array([0, 0.5, 1]) * t, atol=1e-12)
        assert at(r, t, "n") == pytest.approx(t, abs=1e-12)      # 3:2 is empty


@BOTH
def test_concatenation(cfmu, fmi_type):
    shapes = {"a": (5,), "B": (2, 3), "C": (3, 2), "D": (2, 3), "E": (3, 2), "F": (1, 3),
              "G": (3, 1), "H": (3, 2)}
    names = [f"{n}[{','.join(str(i + 1) for i in idx)}]" for n, s in shapes.items()
             for idx in np.ndindex(*s)]
    r = run(cfmu, "Concatenation", names, fmi_type)
    ref = {"a": np.array([1, 2, 3, 4, 5]),
           "B": np.hstack([[[1], [2]], [[3, 4], [5, 6]]]),
           "C": np.vstack([[[1, 2]], [[3, 4], [5, 6]]]),
           "D": np.hstack([[[1, 2], [3, 4]], [[5], [6]]]),
           "E": np.array([[1, 2], [3, 4], [5, 6]]),
           "F": np.array([[1, 2, 3]]),
           "G": np.array([[1], [2], [3]]),
           "H": np.column_stack([[1, 2, 3], [4, 5, 6]])}
    for t in T:
        for n, s in shapes.items():
            got = np.array([at(r, t, f"{n}[{','.join(str(i + 1) for i in idx)}]")
                            for idx in np.ndindex(*s)]).reshape(s)
            np.testing.assert_allclose(got, ref[n] * t, atol=1e-12, err_msg=n)


# --------------------------------------------------------------- 10.5 indexing
@BOTH
def test_slices(cfmu, fmi_type):
    names = (["a[1]", "a[2]", "b[1]", "b[2]", "b[3]", "c[1]", "c[2]", "c[3]"] +
             [f"col[{i}]" for i in (1, 2, 3)] + [f"row[{i}]" for i in (1, 2, 3)] +
             [f"S[{i},{j}]" for i in (1, 2) for j in (1, 2)] + ["R[1,1]", "R[1,2]", "R[1,3]"])
    r = run(cfmu, "Slicing", names, fmi_type)
    for t in T:
        x = np.arange(1, 6) * t
        A = np.arange(1, 10).reshape(3, 3) * t
        np.testing.assert_allclose(vals(r, t, "a", 2), x[1:3], atol=1e-12)
        np.testing.assert_allclose(vals(r, t, "b", 3), x[[4, 0, 2]], atol=1e-12)
        np.testing.assert_allclose(vals(r, t, "c", 3), x[0:5:2], atol=1e-12)
        np.testing.assert_allclose(vals(r, t, "col", 3), A[:, 1], atol=1e-12)
        np.testing.assert_allclose(vals(r, t, "row", 3), A[2], atol=1e-12)
        np.testing.assert_allclose(mat(r, t, "S", 2, 2), A[1:3][:, [0, 2]], atol=1e-12)
        np.testing.assert_allclose(mat(r, t, "R", 1, 3), A[0:1, :], atol=1e-12)


@BOTH
def test_end_in_subscripts(cfmu, fmi_type):
    r = run(cfmu, "EndInSubscripts", ["a", "b[1]", "b[2]", "b[3]", "c", "d"], fmi_type)
    for t in T:
        x = np.arange(1, 6) * t
        A = np.array([[1, 2, 3], [4, 5, 6]]) * t
        assert at(r, t, "a") == pytest.approx(x[-1], abs=1e-12)
        np.testing.assert_allclose(vals(r, t, "b", 3), x[-3:], atol=1e-12)
        assert at(r, t, "c") == pytest.approx(A[-1, -2], abs=1e-12)
        assert at(r, t, "d") == pytest.approx(x[2 - 1], abs=1e-12)   # v[end] = 2


@BOTH
def test_indexed_assignment_evaluates_right_side_first(cfmu, fmi_type):
    r = run(cfmu, "IndexedAssignment", [f"v[{i}]" for i in (1, 2, 3)] +
            [f"w[{i}]" for i in (1, 2, 3)] + ["x[1]", "x[2]"], fmi_type)
    for t in T:
        np.testing.assert_allclose(vals(r, t, "v", 3), [3 * t, 2 * t, 3 * t], atol=1e-12)
        # w[{3, 1}] := {w[1], w[3]}*t with w = {1, 2, 3}: w[3] = t, w[1] = 3t
        np.testing.assert_allclose(vals(r, t, "w", 3), [3 * t, 2, t], atol=1e-12)
        np.testing.assert_allclose(vals(r, t, "x", 2), [2 * t, t], atol=1e-12)


def test_subscript_of_a_parenthesised_expression(tmp_path):
    # "(" output-expression-list ")" [ array-subscripts ] (the specification after 3.6,
    # section 10.5: "It is possible to index a general expression by enclosing it in
    # parenthesis"); the reference is numpy's product of the same matrices
    from conformance_helpers import build_fmu
    path = build_fmu(MODELS / "ExpressionSubscript.mo", "ExpressionSubscript", tmp_path)
    r = simulate(str(path), ["c[1]", "c[2]", "d"], stop=1.0, dt=0.25)
    for t in T:
        A = np.array([[1, 2], [3, 4]]) * t
        np.testing.assert_allclose(vals(r, t, "c", 2), (A @ A)[:, 1], atol=1e-12)
        assert at(r, t, "d") == pytest.approx((A @ A)[1, 0] + 2 * t, abs=1e-12)


def test_subscript_of_a_parenthesised_list_is_a_syntax_error(tmp_path):
    from pyharness.exporter.errors import ModelicaSyntaxError
    mo = tmp_path / "TupleSubscript.mo"
    mo.write_text("model TupleSubscript\n  Real a = 1;\n  Real b = 2;\n"
                  "  Real c = (a, b)[1];\nend TupleSubscript;\n")
    with pytest.raises(ModelicaSyntaxError) as exc:
        export(mo, "TupleSubscript", tmp_path)
    assert f"{mo}:4:" in str(exc.value) and "parenthesised list" in str(exc.value)


# ------------------------------------------------- 10.3 built-in array functions
@BOTH
def test_size_and_ndims(cfmu, fmi_type):
    r = run(cfmu, "SizeFunctions", ["n1", "n3", "s[1]", "s[2]", "s[3]", "nd"], fmi_type)
    for t in T:
        assert [at(r, t, n) for n in ("n1", "n3", "s[1]", "s[2]", "s[3]", "nd")] == \
            [4, 6, 4, 1, 6, 3]


@BOTH
def test_fill_zeros_ones_identity_diagonal_linspace(cfmu, fmi_type):
    names = ([f"F[{i},{j}]" for i in (1, 2) for j in (1, 2, 3)] + ["Z[1]", "Z[2]"] +
             [f"O[{i}]" for i in (1, 2, 3)] +
             [f"I[{i},{j}]" for i in (1, 2, 3) for j in (1, 2, 3)] +
             [f"D[{i},{j}]" for i in (1, 2, 3) for j in (1, 2, 3)] +
             [f"L[{i}]" for i in range(1, 6)])
    r = run(cfmu, "SpecialConstructors", names, fmi_type)
    for t in T:
        np.testing.assert_allclose(mat(r, t, "F", 2, 3), np.full((2, 3), t), atol=1e-12)
        np.testing.assert_allclose(vals(r, t, "Z", 2), [t, t], atol=1e-12)
        np.testing.assert_allclose(vals(r, t, "O", 3), [t] * 3, atol=1e-12)
        np.testing.assert_allclose(mat(r, t, "I", 3, 3), np.eye(3) * t, atol=1e-12)
        np.testing.assert_allclose(mat(r, t, "D", 3, 3), np.diag([1, 2, 3]) * t, atol=1e-12)
        np.testing.assert_allclose(vals(r, t, "L", 5), np.linspace(0, 1, 5) * t, atol=1e-12)


@BOTH
def test_scalar_vector_matrix(cfmu, fmi_type):
    r = run(cfmu, "DimensionConversion", ["s", "v[1]", "v[2]", "v[3]", "M[1,1]", "M[2,1]",
                                          "M[3,1]"], fmi_type)
    for t in T:
        assert at(r, t, "s") == pytest.approx(2 * t, abs=1e-12)
        np.testing.assert_allclose(vals(r, t, "v", 3), np.array([1, 2, 3]) * t, atol=1e-12)
        np.testing.assert_allclose(mat(r, t, "M", 3, 1), np.array([[1], [2], [3]]) * t,
                                   atol=1e-12)


@BOTH
def test_reductions_sum_product_min_max(cfmu, fmi_type):
    r = run(cfmu, "Reductions", ["s", "sA", "p", "mn", "mx", "m2", "M2"], fmi_type, dt=0.05)
    for i in range(21):
        t = round(0.05 * i, 10)
        x = np.array([3, -1, 4, 1.5]) * (1 + t)
        A = np.array([[1, 2], [3, 4]]) * (1 + t)
        assert at(r, t, "s") == pytest.approx(x.sum(), rel=1e-12)
        assert at(r, t, "sA") == pytest.approx(A.sum(), rel=1e-12)
        assert at(r, t, "p") == pytest.approx(x.prod(), rel=1e-12)
        assert at(r, t, "mn") == pytest.approx(x.min(), rel=1e-12)
        assert at(r, t, "mx") == pytest.approx(A.max(), rel=1e-12)
        assert at(r, t, "m2") == pytest.approx(min(t, 0.5), abs=1e-12)
        assert at(r, t, "M2") == pytest.approx(max(1 - t, 0.25), abs=1e-12)


@BOTH
def test_reduction_expressions(cfmu, fmi_type):
    r = run(cfmu, "ReductionExpressions", ["s", "p", "mx", "mn", "e"], fmi_type)
    i = np.arange(1, 6)
    for t in T:
        assert at(r, t, "s") == pytest.approx(np.sum(np.arange(1, 5) ** 2) * t, abs=1e-12)
        assert at(r, t, "p") == pytest.approx(120 * t, abs=1e-12)
        assert at(r, t, "mx") == pytest.approx(np.max(np.sin(i)) * t, abs=1e-12)
        assert at(r, t, "mn") == pytest.approx(np.min(i * (i - 3)) * t, abs=1e-12)
        assert at(r, t, "e") == pytest.approx(t, abs=1e-12)      # empty sum


@BOTH
def test_transpose_cross_outer_product_symmetric_skew(cfmu, fmi_type):
    names = ([f"At[{i},{j}]" for i in (1, 2, 3) for j in (1, 2)] +
             [f"c[{i}]" for i in (1, 2, 3)] +
             [f"O[{i},{j}]" for i in (1, 2) for j in (1, 2, 3)] +
             [f"S[{i},{j}]" for i in (1, 2) for j in (1, 2)] +
             [f"K[{i},{j}]" for i in (1, 2, 3) for j in (1, 2, 3)])
    r = run(cfmu, "MatrixFunctions", names, fmi_type)
    for t in T:
        A = np.array([[1, 2, 3], [4, 5, 6]]) * t
        np.testing.assert_allclose(mat(r, t, "At", 3, 2), A.T, atol=1e-12)
        np.testing.assert_allclose(vals(r, t, "c", 3), np.cross([1, 0, 0], [0, t, 0]),
                                   atol=1e-12)
        np.testing.assert_allclose(mat(r, t, "O", 2, 3), np.outer([1, 2], [1, 2, 3]) * t,
                                   atol=1e-12)
        np.testing.assert_allclose(mat(r, t, "S", 2, 2), np.array([[1, 2], [2, 4]]) * t,
                                   atol=1e-12)
        np.testing.assert_allclose(mat(r, t, "K", 3, 3),
                                   np.array([[0, -3, 2], [3, 0, -1], [-2, 1, 0]]) * t,
                                   atol=1e-12)


# ------------------------------------------------------------ 10.6 operators
@BOTH
def test_matrix_and_vector_products(cfmu, fmi_type):
    names = (["Ax[1]", "Ax[2]", "yA[1]", "yA[2]", "yA[3]", "xx", "yAx"] +
             [f"AB[{i},{j}]" for i in (1, 2) for j in (1, 2)])
    r = run(cfmu, "MatrixProducts", names, fmi_type)
    A = np.array([[1, 2, 3], [4, 5, 6]])
    y = np.array([2, 3])
    for t in T:
        B = np.array([[1, 0], [0, 1], [1, 1]]) * t
        x = np.array([1, -1, 2]) * t
        np.testing.assert_allclose(vals(r, t, "Ax", 2), A @ x, atol=1e-12)
        np.testing.assert_allclose(vals(r, t, "yA", 3), y @ A, atol=1e-12)
        assert at(r, t, "xx") == pytest.approx(x @ x, abs=1e-12)
        np.testing.assert_allclose(mat(r, t, "AB", 2, 2), A @ B, atol=1e-12)
        assert at(r, t, "yAx") == pytest.approx(y @ A @ x, abs=1e-12)


@BOTH
def test_elementwise_operators(cfmu, fmi_type):
    ops = ["sum_", "diff", "neg", "prod", "quot", "pow", "pw2", "sadd", "ssub", "smul",
           "sdiv", "sdiv2"]
    names = [f"{o}[{i}]" for o in ops for i in (1, 2, 3)] + \
        [f"M[{i},{j}]" for i in (1, 2) for j in (1, 2)]
    r = run(cfmu, "ElementwiseOperators", names, fmi_type)
    b = np.array([4.0, 5, 6])
    for t in T:
        a = np.array([1.0, 2, 3]) * (1 + t)
        ref = {"sum_": a + b, "diff": a - b, "neg": -a, "prod": a * b, "quot": a / b,
               "pow": a ** 2, "pw2": 2 ** a, "sadd": a + 1, "ssub": 1 - a, "smul": 2 * a,
               "sdiv": a / 2, "sdiv2": 6 / a}
        for o in ops:
            np.testing.assert_allclose(vals(r, t, o, 3), ref[o], rtol=1e-12, err_msg=o)
        np.testing.assert_allclose(mat(r, t, "M", 2, 2),
                                   np.array([[1, 2], [3, 4]]) * np.array([[t, 1], [1, t]]),
                                   atol=1e-12)


@BOTH
def test_built_in_functions_vectorised(cfmu, fmi_type):
    r = run(cfmu, "VectorizedBuiltins", [f"{n}[{i}]" for n in "seaq" for i in (1, 2, 3)],
            fmi_type)
    for t in T:
        x = np.array([0.1, 0.2, 0.3]) * (1 + t)
        for n, f in (("s", np.sin), ("e", np.exp), ("a", np.abs), ("q", np.sqrt)):
            np.testing.assert_allclose(vals(r, t, n, 3), f(x), rtol=1e-12, err_msg=n)


def test_scalar_plus_array_is_an_error(tmp_path):
    # 10.6.2: a + b needs size(a) = size(b); only a .+ b takes a scalar and an array
    refused(tmp_path, "ScalarPlusArray", "a + 1; // scalar + array", ModelError, "size")
    refused(tmp_path, "ScalarMinusArray", "- a; // scalar - array", ModelError,
            "equal sizes")


def test_size_mismatch_is_an_error(tmp_path):
    refused(tmp_path, "SizeMismatch", "// sizes differ", ModelError, "differ")


def test_matrix_power_translated_or_refused(tmp_path):
    try:
        export(MO, "Arrays.MatrixPower", tmp_path)
    except UnsupportedConstruct as exc:
        assert f"{MO}:{line_of('// matrix power')}:" in str(exc)
        return
    path = next(tmp_path.glob("*.fmu"))
    r = simulate(str(path), ["P[1,2]"], stop=1.0, dt=0.25)
    for t in T:
        assert at(r, t, "P[1,2]") == pytest.approx(3 * t, abs=1e-12)


# --------------------------------------------------- 10.6.1 array equations
@BOTH
def test_array_equations(cfmu, fmi_type):
    names = ["x[1]", "x[2]", "y[1]", "y[2]", "y[3]"] + \
        [f"z[{i},{j}]" for i in (1, 2) for j in (1, 2)]
    r = run(cfmu, "ArrayEquations", names, fmi_type)
    A = np.array([[2.0, 1], [1, 3]])
    for t in T:
        np.testing.assert_allclose(vals(r, t, "x", 2), np.linalg.solve(A, [t, 2 * t]),
                                   atol=1e-12)
        np.testing.assert_allclose(vals(r, t, "y", 3), np.array([1, 2, 3]) * t, atol=1e-12)
        np.testing.assert_allclose(mat(r, t, "z", 2, 2), np.array([[1, 3], [2, 4]]) * t,
                                   atol=1e-12)


@BOTH
def test_array_of_states(cfmu, fmi_type):
    r = run(cfmu, "ArrayStates", ["x[1]", "x[2]", "x[3]"], fmi_type)
    for t in T:
        np.testing.assert_allclose(vals(r, t, "x", 3), np.exp(-np.array([1, 2, 3]) * t),
                                   rtol=1e-5)


@BOTH
def test_for_equations_over_arrays(cfmu, fmi_type):
    names = [f"x[{i}]" for i in range(1, 5)] + [f"y[{i}]" for i in range(1, 5)] + \
        [f"M[{i},{j}]" for i in (1, 2) for j in (1, 2, 3)]
    r = run(cfmu, "ForEquations", names, fmi_type)
    for t in T:
        x = np.arange(1, 5) * t
        np.testing.assert_allclose(vals(r, t, "x", 4), x, atol=1e-12)
        np.testing.assert_allclose(vals(r, t, "y", 4), t + np.concatenate([[0], np.cumsum(
            x[1:])]), atol=1e-12)
        np.testing.assert_allclose(mat(r, t, "M", 2, 3), 10 * np.arange(1, 3)[:, None] +
                                   np.arange(1, 4)[None, :] * t, atol=1e-12)


@BOTH
def test_run_time_subscript_out_of_range_fails_the_simulation(cfmu, fmi_type, capfd):
    # fmpy's default logger prints the FMU's messages (a logger= callback would outlive
    # its simulation inside fmpy's logging proxy and crash a later FMU that logs)
    with pytest.raises(Exception):
        simulate(cfmu(MO, "Arrays.RunTimeSubscriptOutOfRange"), ["y"], stop=1.0, dt=0.25,
                 fmi_type=fmi_type)
    text = capfd.readouterr().out
    assert "subscript of x out of range 1..3" in text, text
    assert f"{MO}:{line_of('// k = 0 after t = 0.5')}" in text, text


@BOTH
def test_loop_bound_parameter_beyond_the_array_fails(cfmu, fmi_type):
    """A tunable loop bound n set past size(x): the loop's x[i] must not write past x."""
    path = cfmu(MO, "Arrays.LoopBoundParameter")
    r = simulate(path, ["x[1]", "x[2]", "x[3]"], stop=1.0, dt=0.25, fmi_type=fmi_type)
    for t in T:
        np.testing.assert_allclose(vals(r, t, "x", 3), np.arange(1, 4) * t, atol=1e-12)
    r = simulate(path, ["x[1]", "x[2]", "x[3]"], stop=1.0, dt=0.25, fmi_type=fmi_type,
                 start_values={"n": 2})
    for t in T:
        np.testing.assert_allclose(vals(r, t, "x", 3), [t, 2 * t, 0], atol=1e-12)
    with pytest.raises(Exception):
        simulate(path, ["x[1]"], stop=1.0, dt=0.25, fmi_type=fmi_type, start_values={"n": 4})
