"""Specification chapter 12 (functions): 12.2 (a function can be recursive; the sizes of
array results and array locals are given by the inputs, constants or evaluable expressions),
12.4.1 (positional and named arguments, default values), 12.4.3 (multiple outputs), 12.4.4
(initialization and binding equations of locals), 12.4.6 (automatic vectorization of scalar
functions), 12.1.2 (return) and chapter 11 statements in function bodies. References: closed
forms and NumPy written by hand, math.factorial."""
import math
from math import factorial

import numpy as np
import pytest

from conformance_helpers import BOTH, MODELS, at, export, simulate
from pyharness.exporter.errors import ModelError, UnsupportedConstruct

MO = "Functions.mo"
T = [0.0, 0.25, 0.5, 0.75, 1.0]


def line_of(text, mo=MO):
    """The line of models/<mo> that contains `text` (refusals must name it)."""
    lines = (MODELS / mo).read_text().splitlines()
    hits = [k for k, line in enumerate(lines, 1) if text in line]
    assert len(hits) == 1, (text, hits)
    return hits[0]


def run(cfmu, cls, names, fmi_type, stop=1.0, dt=0.25, **kw):
    return simulate(cfmu(MO, f"Functions.{cls}"), names, stop=stop, dt=dt, fmi_type=fmi_type,
                    **kw)


def refused(tmp_path, cls, marker, kind=UnsupportedConstruct, what="unsupported construct"):
    with pytest.raises(kind) as exc:
        export(MO, f"Functions.{cls}", tmp_path)
    msg = str(exc.value)
    assert f"{MO}:{line_of(marker)}:" in msg, msg
    assert what in msg, msg
    return msg


# ------------------------------------------------ 12.2: sizes given by Integer inputs
@BOTH
def test_output_sized_by_a_literal_argument(cfmu, fmi_type):
    r = run(cfmu, "SizeFromLiteral", [f"y[{i}]" for i in (1, 2, 3)], fmi_type)
    for t in T:
        for i in (1, 2, 3):
            assert at(r, t, f"y[{i}]") == pytest.approx(i * t, abs=1e-12)


@BOTH
def test_output_sized_by_a_parameter_argument(cfmu, fmi_type):
    names = [f"y[{i}]" for i in range(1, 5)] + [f"z[{i}]" for i in range(1, 8)]
    r = run(cfmu, "SizeFromParameter", names, fmi_type)
    for t in T:
        for i in range(1, 5):
            assert at(r, t, f"y[{i}]") == pytest.approx(i * t, abs=1e-12)
        for i in range(1, 8):
            assert at(r, t, f"z[{i}]") == pytest.approx(2 * i * t, abs=1e-12)


def test_size_parameter_becomes_a_constant_of_the_fmu(cfmu):
    """The result size was fixed at export with p = 4, so p cannot be set afterwards."""
    import fmpy
    md = fmpy.read_model_description(cfmu(MO, "Functions.SizeFromParameter"))
    p = next(v for v in md.modelVariables if v.name == "p")
    assert (p.causality, p.variability, p.start) == ("local", "constant", "4")
    with pytest.raises(Exception, match="p"):
        fmpy.simulate_fmu(cfmu(MO, "Functions.SizeFromParameter"), stop_time=0.1,
                          start_values={"p": 5})


@BOTH
def test_protected_array_sized_by_an_input(cfmu, fmi_type):
    r = run(cfmu, "ProtectedSized", ["s"], fmi_type)
    for t in T:
        x = 1 + t
        assert at(r, t, "s") == pytest.approx(x + x**2 + x**3, rel=1e-12)


@BOTH
def test_output_sized_by_size_of_an_input_array(cfmu, fmi_type):
    r = run(cfmu, "SizeOfInputArray", [f"b[{i}]" for i in range(1, 5)] +
            [f"d[{i}]" for i in range(1, 4)], fmi_type)
    for t in T:
        a = np.array([t, 2 * t, 3 * t, 4 * t])
        np.testing.assert_allclose([at(r, t, f"b[{i}]") for i in range(1, 5)], a[::-1],
                                   atol=1e-12)
        p = np.array([t, t**2, t**3, t**4])
        np.testing.assert_allclose([at(r, t, f"d[{i}]") for i in range(1, 4)], np.diff(p),
                                   atol=1e-12)


@BOTH
def test_inlined_function_sized_by_an_input(cfmu, fmi_type):
    r = run(cfmu, "InlinedSized", ["v[1]", "v[2]", "v[3]", "w[1]", "w[2]"], fmi_type)
    for t in T:
        assert [at(r, t, f"v[{i}]") for i in (1, 2, 3)] == pytest.approx([t] * 3, abs=1e-12)
        assert [at(r, t, f"w[{i}]") for i in (1, 2)] == pytest.approx([-t] * 2, abs=1e-12)


def test_size_from_a_time_varying_argument_is_refused(tmp_path):
    msg = refused(tmp_path, "SizeFromVariable", "sum(ramp(k, time)); // refused here")
    assert "'n'" in msg and "ramp" in msg


# -------------------------------------------------------------- 12.2: recursion
@BOTH
def test_recursive_factorial_constant_argument(cfmu, fmi_type):
    r = run(cfmu, "FactorialConstant", ["y"], fmi_type)
    for t in T:
        assert at(r, t, "y") == pytest.approx(factorial(5) * t, rel=1e-12, abs=1e-12)


@BOTH
def test_recursive_factorial_parameter_argument(cfmu, fmi_type):
    r = run(cfmu, "FactorialParameter", ["y"], fmi_type)
    for t in T:
        assert at(r, t, "y") == pytest.approx(factorial(6) + t, rel=1e-12)


@BOTH
def test_recursive_factorial_run_time_argument(cfmu, fmi_type):
    r = run(cfmu, "FactorialRunTime", ["y", "k"], fmi_type, dt=0.05)
    for t in [0.05 * i for i in range(21)]:
        t = round(t, 10)
        k = math.floor(4 * t + 1e-12) + 1
        if abs(4 * t - round(4 * t)) < 1e-9 and t not in (0.0, 1.0):
            continue  # at the switching instant itself either side is right
        assert at(r, t, "k") == k, t
        assert at(r, t, "y") == factorial(k), t


@BOTH
def test_recursive_fibonacci_in_if_statement(cfmu, fmi_type):
    fibs = [0, 1]
    while len(fibs) < 12:
        fibs.append(fibs[-1] + fibs[-2])
    r = run(cfmu, "Fibonacci", ["y", "y10", "k"], fmi_type, dt=0.05)
    for i in range(21):
        t = round(0.05 * i, 10)
        if abs(10 * t - round(10 * t)) < 1e-9 and 0 < t < 1:
            continue
        k = math.floor(10 * t + 1e-12)
        assert at(r, t, "y") == fibs[k], t
        assert at(r, t, "y10") == pytest.approx(55 + t, rel=1e-12)


@BOTH
def test_recursive_real_function_and_run_time_subscript(cfmu, fmi_type):
    r = run(cfmu, "RecursivePower", ["y", "s"], fmi_type)
    for t in T:
        assert at(r, t, "y") == pytest.approx((1 + t) ** 3, rel=1e-12)
        assert at(r, t, "s") == pytest.approx(6 * t, abs=1e-12)


@BOTH
def test_recursive_calls_in_a_model_algorithm(cfmu, fmi_type):
    r = run(cfmu, "RecursionInAlgorithm", ["y", "s"], fmi_type)
    for t in T:
        assert at(r, t, "y") == factorial(math.floor(3 + t)) + 8
        assert at(r, t, "s") == pytest.approx(3 * t, abs=1e-12)


def test_mutual_recursion_is_refused(tmp_path):
    msg = refused(tmp_path, "MutualRecursion", "isEven(n - 1);")
    assert "mutually recursive" in msg


def test_recursion_on_shrinking_arrays_is_refused(tmp_path):
    msg = refused(tmp_path, "ShrinkingRecursion", "// shrinking")
    assert "recursive call of Functions.total" in msg


# ---------------------------------------- 10.5 inside functions: run-time subscripts
@BOTH
def test_integer_input_as_a_subscript(cfmu, fmi_type):
    r = run(cfmu, "FunctionSubscripts", ["y1", "y2", "y3", "b[1]", "b[2]", "b[3]"], fmi_type,
            dt=0.05)
    for i in range(21):
        t = round(0.05 * i, 10)
        if t == 0.5:
            continue
        x = np.array([t, 10 * t, 100 * t])
        k = 1 if t < 0.5 else 3
        assert at(r, t, "y1") == pytest.approx(x[1], abs=1e-12)       # j = 2
        assert at(r, t, "y2") == pytest.approx(x[k - 1], abs=1e-12)   # k at run time
        assert at(r, t, "y3") == pytest.approx(x[2], abs=1e-12)       # j + 1
        b = x.copy()
        b[k - 1] = -1
        np.testing.assert_allclose([at(r, t, f"b[{i}]") for i in (1, 2, 3)], b, atol=1e-12)


def test_constant_subscript_out_of_range_in_a_function(tmp_path):
    refused(tmp_path, "FunctionSubscriptOutOfRange", "a[4]; // out of range", ModelError,
            "subscript 4 out of range 1..3")
