"""Specification chapter 11 (statements), the for-statement of 11.2.2, and the range vectors of
10.4.2.1: 'j : d : k is the Integer vector {j, j+d, ..., j+n d}, n = div(k - j, d), if j, d
and k are of type Integer', 'the Real vector {j, j+d, ..., j+n d}, n = floor((k-j)/d), if j, d
or k are of type Real'; 'the expression of a for-statement is not restricted to a
parameter-expression'. In models and functions; the range is evaluated once, before the
loop. References: the same sums in Python."""
import math

import numpy as np
import pytest

from conformance_helpers import BOTH, at, export, line_in, simulate
from pyharness.exporter.errors import ModelError, UnsupportedConstruct

MO = "Statements.mo"
T = [0.0, 0.25, 0.5, 0.75, 1.0]


def line_of(text):
    return line_in(MO, text)


def run(cfmu, cls, names, fmi_type):
    return simulate(cfmu(MO, f"Statements.{cls}"), names, stop=1.0, dt=0.25, fmi_type=fmi_type)


def real_range(j, d, k):
    return [j + i * d for i in range(math.floor((k - j) / d) + 1)]


@BOTH
def test_real_range_takes_real_values(cfmu, fmi_type):
    r = run(cfmu, "RealRange", ["s", "c", "k"] + [f"v[{i}]" for i in range(1, 5)], fmi_type)
    values = [1.0, 2.5, 4.0, 5.5]
    assert real_range(1.0, 1.5, 5.5) == values
    for t in T:
        assert at(r, t, "s") == pytest.approx(sum(values))
        assert at(r, t, "c") == 4 and at(r, t, "k") == 4
        np.testing.assert_allclose([at(r, t, f"v[{i}]") for i in range(1, 5)],
                                   np.array(values) * (1 + t), rtol=1e-12)


@BOTH
def test_real_range_with_a_bound_that_changes(cfmu, fmi_type):
    r = run(cfmu, "RealRangeChangingStop", ["s", "n"], fmi_type)
    for t in T:
        values = real_range(0.25, 0.5, 2 + t)
        assert at(r, t, "n") == len(values), t
        assert at(r, t, "s") == pytest.approx(sum(values)), t


@BOTH
def test_integer_ranges(cfmu, fmi_type):
    """10:-3:1 is {10, 7, 4, 1}; 5:1 is empty; 'for i in 1:n' with n changed in the body
    runs n times as n was before the loop."""
    r = run(cfmu, "IntegerRanges", ["m", "e", "k", "n"], fmi_type)
    for t in T:
        assert at(r, t, "m") == sum(range(10, 0, -3)) == 22
        assert at(r, t, "e") == 0
        assert at(r, t, "k") == 3 and at(r, t, "n") == 6


@BOTH
def test_vector_ranges(cfmu, fmi_type):
    r = run(cfmu, "VectorRanges", ["s", "w"], fmi_type)
    for t in T:
        assert at(r, t, "s") == 17
        assert at(r, t, "w") == pytest.approx(2 * t)


@BOTH
def test_real_range_in_a_function(cfmu, fmi_type):
    r = run(cfmu, "FunctionRealRange", ["y1", "y2"], fmi_type)
    for t in T:
        assert at(r, t, "y1") == pytest.approx(sum(real_range(1, 0.5, 3)))
        assert at(r, t, "y2") == pytest.approx(sum(real_range(0.25, 0.5, 2 + t))), t


def test_step_known_only_at_run_time_is_refused(tmp_path):
    with pytest.raises(UnsupportedConstruct) as exc:
        export(MO, "Statements.ChangingStep", tmp_path)
    msg = str(exc.value)
    assert f"{MO}:{line_of('// changing step')}:" in msg and "step" in msg, msg


@BOTH
def test_range_vectors_in_equations(cfmu, fmi_type):
    path = cfmu(MO, "Statements.RangeValues")
    r = simulate(path, [f"w[{i}]" for i in range(1, 5)] + [f"u[{i}]" for i in (1, 2, 3)] +
                 [f"iv[{i}]" for i in range(1, 5)], stop=1.0, dt=0.25, fmi_type=fmi_type)
    for t in T:
        assert [at(r, t, f"w[{i}]") for i in range(1, 5)] == [1.0, 2.5, 4.0, 5.5]
        np.testing.assert_allclose([at(r, t, f"u[{i}]") for i in (1, 2, 3)],
                                   np.array([0.5, 1.0, 1.5]) * t, rtol=1e-12)
        assert [at(r, t, f"iv[{i}]") for i in range(1, 5)] == [10, 7, 4, 1]


def test_real_range_value_as_subscript_is_an_error(tmp_path):
    """1.0:3.0 is a Real vector (10.4.2.1) and subscripts are Integer (10.5)."""
    with pytest.raises(ModelError) as exc:
        export(MO, "Statements.RealRangeSubscript", tmp_path)
    msg = str(exc.value)
    assert f"{MO}:{line_of('// Real subscript')}:" in msg, msg
    assert "subscript" in msg and "integer" in msg.lower(), msg


@BOTH
def test_elseif_condition_with_a_call_is_evaluated_only_when_reached(cfmu, fmi_type):
    """11.2.6: the branches are tested in order; the elseif condition calls a function with an
    array result that fails for u < 0.3, so it must not run while the first branch is taken."""
    r = run(cfmu, "ElseifCall", ["y"], fmi_type)
    for t in T:
        want = 1 if t < 0.3 else 2 if 5 * t > 4.5 else 3
        assert at(r, t, "y") == want, t


@BOTH
def test_while_condition_with_a_call_is_evaluated_at_every_iteration(cfmu, fmi_type):
    """11.2.3: the condition, which calls a function with an array result (sum(halves(x)) is
    x), is tested before every iteration; the loop halves x = 8 (1 + t) until x <= 1."""
    r = run(cfmu, "WhileCall", ["x", "k"], fmi_type)
    for t in T:
        x, k = 8 * (1 + t), 0
        while k < 100 and x > 1:
            x, k = x / 2, k + 1
        assert at(r, t, "k") == k and at(r, t, "x") == pytest.approx(x, rel=1e-12), t
