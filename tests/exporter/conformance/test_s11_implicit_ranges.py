"""Specification sections 8.3.2.2 and 11.2.2.2 (implicit iteration ranges) and 11.2.2.1
(types as iteration ranges): ``for i loop`` takes the range ``1:size(a, k)`` of the arrays
``i`` subscripts (also in reductions and array constructors, and with several iterators),
the values of the enumeration type or of Boolean when that declares the dimension; all such
arrays must give the same range. ``Boolean`` and ``false:true`` are ranges over false, true.
References: the loops written out by hand."""
import numpy as np
import pytest

from conformance_helpers import BOTH, assert_refused, at, simulate, vals
from pyharness.exporter.errors import ModelError

MO = "ImplicitRanges.mo"
T = [0.0, 0.5, 1.0]


def run(cfmu, cls, names, fmi_type):
    return simulate(cfmu(MO, f"ImplicitRanges.{cls}"), names, stop=1.0, dt=0.5,
                    fmi_type=fmi_type)


@BOTH
def test_for_equation_without_range(cfmu, fmi_type):
    r = run(cfmu, "Equations", [f"{a}[{i}]" for a in "xy" for i in range(1, 5)], fmi_type)
    for t in T:
        x = np.arange(1, 5) * t
        np.testing.assert_allclose(vals(r, t, "x", 4), x, atol=1e-12)
        np.testing.assert_allclose(vals(r, t, "y", 4), 2 * x, atol=1e-12)


@BOTH
def test_for_statement_without_range_one_and_two_iterators(cfmu, fmi_type):
    names = [f"x[{i}]" for i in range(1, 4)] + [f"m[{i},{j}]" for i in (1, 2)
                                                  for j in (1, 2, 3)]
    r = run(cfmu, "Statements", names, fmi_type)
    for t in T:
        np.testing.assert_allclose(vals(r, t, "x", 3), np.arange(1, 4) + t, atol=1e-12)
        for i in (1, 2):
            for j in (1, 2, 3):
                assert at(r, t, f"m[{i},{j}]") == 10 * i + j


@BOTH
def test_reduction_and_constructor_without_range(cfmu, fmi_type):
    r = run(cfmu, "Reduction", ["s", "v[1]", "v[2]", "v[3]"], fmi_type)
    for t in T:
        x = np.array([1.0, 2.0, 3.0]) * t
        assert at(r, t, "s") == pytest.approx(float(np.sum(x ** 2)), abs=1e-12)
        np.testing.assert_allclose(vals(r, t, "v", 3), x * np.arange(1, 4), atol=1e-12)


@BOTH
def test_enumeration_and_boolean_ranges(cfmu, fmi_type):
    names = [f"a[{i}]" for i in (1, 2, 3)] + ["b[1]", "b[2]", "c[1]", "c[2]"] + \
        [f"d[{i}]" for i in (1, 2, 3)]
    r = run(cfmu, "TypeRanges", names, fmi_type)
    for t in T:
        np.testing.assert_allclose(vals(r, t, "a", 3), np.arange(1, 4) * t, atol=1e-12)
        # element 1 is the index false, element 2 the index true (10.1)
        np.testing.assert_allclose(vals(r, t, "b", 2), [-t, t], atol=1e-12)
        np.testing.assert_allclose(vals(r, t, "c", 2), [3 * t, 2 * t], atol=1e-12)
        np.testing.assert_allclose(vals(r, t, "d", 3), [-1, 2, 3], atol=1e-12)


@BOTH
def test_for_statement_over_boolean(cfmu, fmi_type):
    r = run(cfmu, "BooleanStatements", ["b[1]", "b[2]"], fmi_type)
    for t in T:
        np.testing.assert_allclose(vals(r, t, "b", 2), [7 * t, 5 * t], atol=1e-12)


@pytest.mark.parametrize("cls, marker, what", [
    ("Ambiguous", "      x[i] = y[i];", "is ambiguous"),
    ("NoSubscript", "      x = {i, i};", "no array to deduce it from"),
])
def test_range_that_cannot_be_deduced_is_rejected(tmp_path, cls, marker, what):
    # the error names the for-loop, whose line is the one before the marker
    from conformance_helpers import export, line_in
    with pytest.raises(ModelError) as exc:
        export(MO, f"ImplicitRanges.{cls}", tmp_path)
    msg = str(exc.value)
    assert f"{MO}:{line_in(MO, marker) - 1}:" in msg and what in msg, msg
