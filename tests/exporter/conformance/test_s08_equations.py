"""Specification chapter 8 (equations), without when-equations and events (test_s08_when.py):
8.3.1 simple equality equations (acausal, any order, the unknown on either side), 8.3.2
for-equations (ranges, nested, several iterators, implicit ranges), 8.3.4 if-equations
(parameter and time-varying conditions, branch sizes), 8.4 the single assignment rule and
balanced models. References: closed forms written by hand, NumPy (linalg.solve, roots)."""
import numpy as np
import pytest

from conformance_helpers import BOTH, MODELS, assert_refused, at, export, line_in, simulate, vals
from pyharness.exporter.errors import ModelError, UnsupportedConstruct

MO = "Equations.mo"
T = [0.0, 0.25, 0.5, 0.75, 1.0]


def line_of(text, mo=MO):
    return line_in(mo, text)


def run(cfmu, cls, names, fmi_type, stop=1.0, dt=0.25, **kw):
    return simulate(cfmu(MO, f"Equations.{cls}"), names, stop=stop, dt=dt, fmi_type=fmi_type,
                    **kw)



def refused(tmp_path, cls, marker, kind=UnsupportedConstruct, what="unsupported construct",
            mo=MO):
    return assert_refused(tmp_path, mo, f"Equations.{cls}" if mo == MO else cls, marker, kind,
                          what, sep="")


# --------------------------------------------------- 8.3.1 simple equality equations
@BOTH
def test_expressions_on_both_sides(cfmu, fmi_type):
    r = run(cfmu, "ExpressionOnBothSides", ["x", "y"], fmi_type)
    for t in T:
        assert at(r, t, "x") == pytest.approx(1.5 * t, abs=1e-12)
        assert at(r, t, "y") == pytest.approx(0.5 * t, abs=1e-12)


@BOTH
def test_equation_order_does_not_matter(cfmu, fmi_type):
    r = run(cfmu, "OrderIrrelevant", ["a", "b", "c"], fmi_type)
    for t in T:
        assert [at(r, t, n) for n in "abc"] == pytest.approx([t, 2 * t, 3 * t], abs=1e-12)


@BOTH
def test_unknown_on_the_right_side(cfmu, fmi_type):
    r = run(cfmu, "SolvedForTheRightSide", ["x", "y"], fmi_type)
    for t in T:
        assert at(r, t, "x") == pytest.approx((t + 1) / 2, abs=1e-12)
        assert at(r, t, "y") == pytest.approx(3 / (1 + t), rel=1e-12)


@BOTH
def test_differential_equations(cfmu, fmi_type):
    r = run(cfmu, "DifferentialEquation", ["x", "v"], fmi_type)
    for t in T:
        assert at(r, t, "x") == pytest.approx(np.cos(t), abs=1e-5)
        assert at(r, t, "v") == pytest.approx(-np.sin(t), abs=1e-5)


@BOTH
def test_derivative_inside_an_expression(cfmu, fmi_type):
    r = run(cfmu, "ImplicitDerivative", ["x"], fmi_type)
    for t in T:
        ref = (np.sin(t) - 2 * np.cos(t)) / 5 + 0.4 * np.exp(-t / 2)
        assert at(r, t, "x") == pytest.approx(ref, abs=1e-5)


@BOTH
def test_declaration_equation(cfmu, fmi_type):
    r = run(cfmu, "DeclarationEquation", ["x", "y"], fmi_type)
    for t in T:
        assert at(r, t, "y") == pytest.approx(6 * np.exp(-t), rel=1e-5)


@BOTH
def test_simultaneous_linear_equations(cfmu, fmi_type):
    r = run(cfmu, "LinearSystem", ["x", "y", "z"], fmi_type)
    A = np.array([[1.0, 2, -1], [2, -1, 1], [1, 1, 1]])
    for t in T:
        ref = np.linalg.solve(A, [t, 1, 2 * t])
        np.testing.assert_allclose([at(r, t, n) for n in "xyz"], ref, atol=1e-10)


@BOTH
def test_nonlinear_equation(cfmu, fmi_type):
    r = run(cfmu, "NonlinearEquation", ["x"], fmi_type)
    for t in T:
        roots = np.roots([1, 0, 1, -(2 + t)])
        ref = roots[np.abs(roots.imag) < 1e-12].real[0]
        assert at(r, t, "x") == pytest.approx(ref, abs=1e-8)


# ----------------------------------------------------------- 8.3.2 for-equations
@BOTH
def test_for_equation_ranges(cfmu, fmi_type):
    names = [f"{n}[{i}]" for n, m in (("a", 3), ("b", 3), ("c", 4), ("d", 3))
             for i in range(1, m + 1)]
    r = run(cfmu, "ForRanges", names, fmi_type)
    for t in T:
        np.testing.assert_allclose(vals(r, t, "a", 3), np.arange(1, 4) * t, atol=1e-12)
        np.testing.assert_allclose(vals(r, t, "b", 3), np.arange(1, 4) + t, atol=1e-12)
        np.testing.assert_allclose(vals(r, t, "c", 4), np.arange(1, 8, 2) * t, atol=1e-12)
        np.testing.assert_allclose(vals(r, t, "d", 3), np.array([3, 2, 1]) * t, atol=1e-12)


@BOTH
def test_nested_for_and_several_iterators(cfmu, fmi_type):
    names = [f"{n}[{i},{j}]" for n in "MN" for i in (1, 2) for j in (1, 2, 3)]
    r = run(cfmu, "NestedFor", names, fmi_type)
    i, j = np.meshgrid(np.arange(1, 3), np.arange(1, 4), indexing="ij")
    for t in T:
        for n, ref in (("M", 10 * i + j + t), ("N", i * j * t)):
            got = np.array([[at(r, t, f"{n}[{a},{b}]") for b in (1, 2, 3)] for a in (1, 2)])
            np.testing.assert_allclose(got, ref, atol=1e-12, err_msg=n)


@BOTH
def test_for_over_a_vector_expression(cfmu, fmi_type):
    r = run(cfmu, "ForOverExpression", ["x[1]", "x[2]", "x[3]"], fmi_type)
    for t in T:
        np.testing.assert_allclose(vals(r, t, "x", 3), [2.5 * t, -t, 4 * t], atol=1e-12)


@BOTH
def test_implicit_iteration_range(cfmu, fmi_type):
    """8.3.2.2 'for i loop': the range 1:size(x, 1) deduced from the subscripts."""
    r = simulate(cfmu("ForImplicitRange.mo", "ForImplicitRange"), ["x[1]", "x[2]", "x[3]"],
                 stop=1.0, dt=0.25, fmi_type=fmi_type)
    for t in T:
        np.testing.assert_allclose(vals(r, t, "x", 3), [t, 2 * t, 3 * t], atol=1e-12)


# ------------------------------------------------------------ 8.3.4 if-equations
@BOTH
def test_if_equation_with_parameter_conditions(cfmu, fmi_type):
    path = cfmu(MO, "Equations.IfParameterCondition")
    r = simulate(path, ["y", "z"], stop=1.0, dt=0.25, fmi_type=fmi_type)
    for t in T:
        assert at(r, t, "y") == pytest.approx(2 * t, abs=1e-12)
        assert at(r, t, "z") == pytest.approx(3 * t, abs=1e-12)
    # a changed parameter either takes effect or cannot be set: never a stale branch
    try:
        r = simulate(path, ["y", "z"], stop=1.0, dt=0.25, fmi_type=fmi_type,
                     start_values={"useA": True, "mode": 1})
    except Exception as exc:
        assert "useA" in str(exc) or "mode" in str(exc), exc
    else:
        for t in T:
            assert (at(r, t, "y"), at(r, t, "z")) == (1, -1)


@BOTH
def test_if_equation_branches_of_different_sizes_parameter_condition(cfmu, fmi_type):
    r = run(cfmu, "IfDifferentCounts", ["x", "y"], fmi_type)
    for t in T:
        assert at(r, t, "x") == pytest.approx(t, abs=1e-12)
        assert at(r, t, "y") == pytest.approx(2 * t, abs=1e-12)


@BOTH
def test_if_equation_with_time_conditions(cfmu, fmi_type):
    r = run(cfmu, "IfTimeCondition", ["y", "z"], fmi_type, dt=0.05)
    for k in range(21):
        t = round(0.05 * k, 10)
        if t in (0.25, 0.5, 0.75):
            continue
        y = 1 if t < 0.5 else 2 * t if t < 0.75 else -t
        assert at(r, t, "y") == pytest.approx(y, abs=1e-12), t
        assert at(r, t, "z") == pytest.approx(y + 1 if t >= 0.25 else 0, abs=1e-12), t


@BOTH
def test_if_equation_with_implicit_branches(cfmu, fmi_type):
    r = run(cfmu, "IfImplicitBranches", ["x"], fmi_type, dt=0.05)
    for k in range(21):
        t = round(0.05 * k, 10)
        if t == 0.5:
            continue
        assert at(r, t, "x") == pytest.approx(t / 2 if t < 0.5 else 1 - t, abs=1e-12), t


def test_if_equation_sizes_must_match_for_time_conditions(tmp_path):
    """8.3.4: with a condition that is not a parameter expression, each branch shall have
    the same number of equations."""
    refused(tmp_path, "IfTimeDifferentCounts", "// different counts", ModelError,
            "different numbers of equations")


# ------------------------------------------------------------ 8.4 balanced models
def test_too_many_equations(tmp_path):
    msg = refused(tmp_path, "TooManyEquations", "// surplus", ModelError, "too many equations")
    assert "2 equations for 1 unknowns" in msg


def test_too_few_equations(tmp_path):
    with pytest.raises(ModelError) as exc:
        export(MO, "Equations.TooFewEquations", tmp_path)
    msg = str(exc.value)
    assert "missing equations" in msg and "y" in msg, msg


def test_too_few_equations_names_the_declaration(tmp_path):
    with pytest.raises(ModelError) as exc:
        export(MO, "Equations.TooFewEquations", tmp_path)
    assert f"{MO}:{line_of('// undetermined')}" in str(exc.value)
