"""Specification section 10.1 (':' in a declaration: the size comes from the binding or an
array attribute, never from other equations), 10.5 (':' and 'end' in subscripts) and 12.4
(a function input of flexible size, sized by each call). References: NumPy."""
import numpy as np
import pytest

from conformance_helpers import BOTH, assert_refused, at, simulate, vals
from pyharness.exporter.errors import ModelError

MO = "Colon.mo"
T = [0.0, 0.5, 1.0]


def run(cfmu, cls, names, fmi_type):
    return simulate(cfmu(MO, f"Colon.{cls}"), names, stop=1.0, dt=0.5, fmi_type=fmi_type)


@BOTH
def test_sizes_from_the_binding_and_an_attribute(cfmu, fmi_type):
    names = ["x[1]", "x[2]", "x[3]", "y[1]", "y[2]", "c[1]", "c[2]", "c[3]", "w[1]", "w[2]",
             "n"]
    r = run(cfmu, "Declarations", names, fmi_type)
    m = np.array([[1, 2], [3, 4], [5, 6]])
    for t in T:
        x = np.array([1.0, 2.0, 3.0]) * t
        np.testing.assert_allclose(vals(r, t, "x", 3), x, atol=1e-12)
        np.testing.assert_allclose(vals(r, t, "y", 2), x[1:], atol=1e-12)
        np.testing.assert_allclose(vals(r, t, "c", 3), m[:, 1] * t, atol=1e-12)
        np.testing.assert_allclose(vals(r, t, "w", 2), [x[0], -x[0]], atol=1e-12)
        assert at(r, t, "n") == 3 + 10 * 3 + 100 * 2 + 1000 * 2


@BOTH
def test_function_input_of_flexible_size(cfmu, fmi_type):
    r = run(cfmu, "FunctionInput", ["a", "b"], fmi_type)
    for t in T:
        assert at(r, t, "a") == pytest.approx(float(np.dot([1, 2, 3], [1, 2, 3])) * t,
                                              abs=1e-12)
        assert at(r, t, "b") == pytest.approx(float(np.dot([1, 2], [4, 5])) * t, abs=1e-12)


def test_size_from_an_equation_is_rejected(tmp_path):
    assert_refused(tmp_path, MO, "Colon.NoBinding", "    Real x[:];", ModelError,
                   "(MLS 10.1 Array Declarations")
