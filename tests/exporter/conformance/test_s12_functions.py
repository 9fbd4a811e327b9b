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

from conformance_helpers import BOTH, assert_refused, at, line_in, simulate
from pyharness.exporter.errors import ModelError, UnsupportedConstruct

MO = "Functions.mo"
T = [0.0, 0.25, 0.5, 0.75, 1.0]


def line_of(text, mo=MO):
    return line_in(mo, text)


def run(cfmu, cls, names, fmi_type, stop=1.0, dt=0.25, **kw):
    return simulate(cfmu(MO, f"Functions.{cls}"), names, stop=stop, dt=dt, fmi_type=fmi_type,
                    **kw)


def refused(tmp_path, cls, marker, kind=UnsupportedConstruct, what="unsupported construct"):
    return assert_refused(tmp_path, MO, f"Functions.{cls}", marker, kind, what)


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


@BOTH
def test_size_from_a_protected_local_bound_to_an_input_size(cfmu, fmi_type):
    """12.4.5: a dimension size given by the inputs: n = size(a, 1) of a protected Integer
    that the algorithm never assigns sizes zeros(n) (s = sum(a) + n)."""
    r = run(cfmu, "SizeFromLocal", ["y"], fmi_type)
    for t in T:
        assert at(r, t, "y") == pytest.approx(6 * t + 3, abs=1e-12)


def test_size_from_an_assigned_local_is_refused_naming_it(tmp_path):
    """Once assigned, the local's value is a run-time value: refused, naming n (not its C
    storage)."""
    msg = refused(tmp_path, "SizeFromAssignedLocal", "z := zeros(n); // refused here",
                  ModelError, "'n' must be known when the model is exported")
    assert "L_" not in msg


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


def rows(r, skip=()):
    """(t, row) for each output row, leaving out rows within 1e-9 of the times in skip."""
    for k, t in enumerate(r["time"]):
        if not any(abs(t - s) < 1e-9 for s in skip):
            yield t, {n: r[n][k] for n in r}


# ----------------------------------------- 12.4.1 positional and named arguments
@BOTH
def test_positional_named_and_default_arguments(cfmu, fmi_type):
    names = ["p1", "p2", "p3", "d1", "d2", "d3", "q1", "q2", "q3", "q4"]
    r = run(cfmu, "Arguments", names, fmi_type)

    def affine(x, a, b=1, c=None):
        return a * x + b + (2 * a if c is None else c)

    for t in T:
        ref = {"p1": affine(t, 2, 3, 4), "p2": affine(t, 2, 3, 4), "p3": affine(t, 2, 3, 4),
               "d1": affine(t, 2), "d2": affine(t, 2, c=0), "d3": affine(t, 3, b=-1),
               "q1": affine(t, 2, 3, 4), "q2": affine(t, 2, 3, 4), "q3": affine(t, 2),
               "q4": affine(t, 3, c=1)}
        for n in names:
            assert at(r, t, n) == pytest.approx(ref[n], abs=1e-12), (n, t)


@pytest.mark.parametrize("cls, marker, text", [
    ("ArgumentTwice", "// twice", "given twice"),
    ("UnknownArgument", "// no such input", "no input 'd'"),
    ("MissingArgument", "// a missing", "missing argument 'a'"),
    ("TooManyArguments", "// too many", "5 arguments"),
])
def test_argument_errors(tmp_path, cls, marker, text):
    """12.4.1: a slot filled twice, a name that is no input, an unfilled slot without a
    default, more positional arguments than inputs are errors."""
    refused(tmp_path, cls, marker, ModelError, text)


# --------------------------------------------------- 12.4.3 multiple outputs
@BOTH
def test_multiple_outputs(cfmu, fmi_type):
    names = ["r", "phi", "m", "rng[1]", "rng[2]", "n", "m2", "rng2[1]", "rng2[2]", "first",
             "a", "b"]
    r = run(cfmu, "MultipleOutputs", names, fmi_type)
    for t in T:
        ref = {"r": np.hypot(1 + t, 1), "phi": np.arctan2(1, 1 + t),
               "m": (t + 2 - 1) / 3, "rng[1]": min(t, 2, -1), "rng[2]": max(t, 2, -1),
               "n": 3, "m2": (1 + 2 + 3 + t) / 3, "rng2[1]": 1, "rng2[2]": 3 + t,
               "first": np.hypot(3, 4 * t) + 1,
               "a": np.hypot(t, 1 + t), "b": np.arctan2(1 + t, t)}
        for n in names:
            assert at(r, t, n) == pytest.approx(ref[n], abs=1e-12), (n, t)


# -------------------------------------------------- 12.4.6 automatic vectorization
@BOTH
def test_vectorized_calls(cfmu, fmi_type):
    names = ([f"s[{i}]" for i in (1, 2, 3)] + [f"a[{i}]" for i in (1, 2, 3)] +
             [f"b[{i},{j}]" for i in (1, 2) for j in (1, 2)] + [f"c[{i}]" for i in range(1, 5)] +
             ["n[1]", "n[2]"])
    r = run(cfmu, "Vectorized", names, fmi_type)
    for t in T:
        i = np.arange(1, 4)
        np.testing.assert_allclose([at(r, t, f"s[{k}]") for k in i], (i * t) ** 2, atol=1e-12)
        np.testing.assert_allclose([at(r, t, f"a[{k}]") for k in i], 1 + i * t, atol=1e-12)
        b = np.array([[1, 2], [3, 4]]) + np.array([[10, 20], [30, 40]]) * t
        np.testing.assert_allclose([[at(r, t, f"b[{p},{q}]") for q in (1, 2)] for p in (1, 2)],
                                   b, atol=1e-12)
        c = np.clip(np.array([-2, 0.2, 0.7, 3]) * t, 0, 0.5)
        np.testing.assert_allclose([at(r, t, f"c[{k}]") for k in range(1, 5)], c, atol=1e-12)
        n = np.abs(np.array([[1, -2], [-3, 4]]) * t).sum(axis=1)
        np.testing.assert_allclose([at(r, t, "n[1]"), at(r, t, "n[2]")], n, atol=1e-12)


def test_vectorized_call_with_arrays_of_different_sizes(tmp_path):
    refused(tmp_path, "VectorizedSizeMismatch", "// sizes differ", ModelError,
            "differ in size")


# ----------------------------------------- chapter 11 statements in function bodies
def collatz_steps(n):
    steps = 0
    while n != 1:
        n = n // 2 if n % 2 == 0 else 3 * n + 1
        steps += 1
    return steps


@BOTH
def test_while_for_break_if_return_in_functions(cfmu, fmi_type):
    r = run(cfmu, "Statements", ["n", "c", "f", "sg", "so", "q", "d", "m", "r"], fmi_type,
            dt=0.05)
    v = [0.1, 0.4, 0.6, 0.9]
    kinks = [k / 26 for k in range(27)] + [k / 6 for k in range(7)] + v + [0.5]
    for t, row in rows(r, skip=kinks):
        n = int(np.floor(1 + 26 * t))
        assert row["n"] == n
        assert row["c"] == collatz_steps(n), t
        assert row["f"] == next((k + 1 for k, x in enumerate(v) if x > t), 0), t
        assert row["sg"] == np.sign(t - 0.5), t
        assert row["so"] == sum(range(1, int(np.floor(1 + 6 * t)) + 1, 2)), t
        # Integer '/' is a Real division; div truncates, mod floors, rem keeps the sign
        assert (row["q"], row["d"], row["m"], row["r"]) == (-3.5, -3, 1, -1)


@BOTH
def test_non_inlined_call_in_a_while_condition(cfmu, fmi_type):
    r = run(cfmu, "CallInWhileCondition", ["n"], fmi_type)
    for t in T:
        x, n = 2.2 + t, 0
        while min(max(x - n, 0), 10) > 0.5:
            n += 1
        assert at(r, t, "n") == n, t


# --------------------------------------- 12.4.4 bindings of outputs and locals
@BOTH
def test_bindings_of_outputs_and_locals(cfmu, fmi_type):
    r = run(cfmu, "Bindings", ["y", "z", "u"], fmi_type)
    for t in T:
        assert at(r, t, "y") == pytest.approx(2 * t + 1, abs=1e-12)     # w = 2x, y = w + 1
        assert at(r, t, "z") == pytest.approx(t + 2 * t + 1, abs=1e-12)  # acc = 0 + x
        assert at(r, t, "u") == pytest.approx(3 * t + 1, abs=1e-12)     # no algorithm


def test_assignment_to_an_input_is_an_error(tmp_path):
    refused(tmp_path, "AssignInput", "// assigns an input", ModelError, "input")


def test_flexible_output_size_is_refused(tmp_path):
    refused(tmp_path, "FlexibleOutput", "// flexible size")


def test_argument_of_the_wrong_declared_size(tmp_path):
    refused(tmp_path, "DeclaredSizeMismatch", "// wrong size", ModelError,
            "the function declares 3")


# ---------------------------------------------------- calls between functions
@BOTH
def test_nested_calls_and_functions_calling_functions(cfmu, fmi_type):
    r = run(cfmu, "NestedCalls", ["y[1]", "y[2]", "q", "s"], fmi_type)
    A = np.array([[1, 2, 3], [4, 5, 6]])
    for t in T:
        np.testing.assert_allclose([at(r, t, "y[1]"), at(r, t, "y[2]")],
                                   A @ (np.array([1, -1, 2]) * t), atol=1e-12)
        x = np.array([1, t])
        assert at(r, t, "q") == pytest.approx(x @ np.array([[2, 1], [1, 3]]) @ x, abs=1e-12)
        assert at(r, t, "s") == pytest.approx((1 + t) ** 4 + 2 * t**2 + 1 + 4, abs=1e-12)


@BOTH
def test_der_of_an_inlined_function(cfmu, fmi_type):
    r = run(cfmu, "InlinedDerivative", ["x", "y", "dy"], fmi_type)
    for t in T:
        assert at(r, t, "y") == pytest.approx(np.exp(-2 * t), abs=1e-5)
        assert at(r, t, "dy") == pytest.approx(-2 * np.exp(-2 * t), abs=1e-5)


def test_empty_function_call_equation_is_refused(tmp_path):
    refused(tmp_path, "EmptyCall", "// empty call")


@BOTH
def test_run_time_subscript_out_of_range_fails_the_simulation(cfmu, fmi_type, capfd):
    """10.5 at run time: k = 4 for a 3-vector inside a function is an error, reported with
    the subscript's file:line, not a read past the array."""
    # fmpy's default logger prints the FMU's messages (a logger= callback would outlive
    # its simulation inside fmpy's logging proxy and crash a later FMU that logs)
    with pytest.raises(Exception):
        simulate(cfmu(MO, "Functions.RunTimeSubscriptOutOfRange"), ["y"], stop=1.0, dt=0.25,
                 fmi_type=fmi_type)
    text = capfd.readouterr().out
    assert "subscript of a out of range 1..3" in text, text
    assert f"{MO}:{line_of('t := a[k];')}" in text, text


@BOTH
def test_a_branch_calling_a_function_that_calls_another(cfmu, fmi_type):
    """12.4 / 3.6.5: the if-expression's condition is the caller's; the body of the function
    called in the branch (itself calling a function) is compiled once, without it (the
    condition's variables leaked into that body: a C compilation error)."""
    r = run(cfmu, "GuardedNestedCall", ["q[1]", "q[2]"], fmi_type)
    for t in (0.0, 0.25, 0.75, 1.0):
        q = np.array([t, 1.0])
        want = 3 * q + 1 if abs(t) + 1 > 1.5 else q
        assert at(r, t, "q[1]") == pytest.approx(want[0], abs=1e-12)
        assert at(r, t, "q[2]") == pytest.approx(want[1], abs=1e-12)
