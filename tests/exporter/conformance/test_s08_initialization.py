"""Specification section 8.6 (initialization): fixed start values, start values given by
parameter expressions, initial equations (on states, derivatives and algebraic variables,
solved together), parameters with fixed = false, calculated parameters, initial(), an
over-determined initial system, initial algorithms. References: closed-form solutions of
the linear ODEs written by hand."""
import numpy as np
import pytest

from conformance_helpers import BOTH, at, export, line_in, simulate
from pyharness.exporter.errors import ModelError, UnsupportedConstruct

MO = "Initialization.mo"
T = [0.0, 0.25, 0.5, 0.75, 1.0]


def line_of(text, mo=MO):
    return line_in(mo, text)


def run(cfmu, cls, names, fmi_type, stop=1.0, dt=0.25, **kw):
    return simulate(cfmu(MO, f"Initialization.{cls}"), names, stop=stop, dt=dt,
                    fmi_type=fmi_type, **kw)


def check(r, name, ref, tol=1e-5):
    for t in T:
        assert at(r, t, name) == pytest.approx(ref(t), abs=tol), (name, t)


@BOTH
def test_fixed_start_value(cfmu, fmi_type):
    check(run(cfmu, "FixedStart", ["x"], fmi_type), "x", lambda t: 2 * np.exp(-t))


@BOTH
def test_start_value_expression(cfmu, fmi_type):
    check(run(cfmu, "StartExpression", ["x"], fmi_type), "x", lambda t: 3 * np.exp(-t))
    r = run(cfmu, "StartExpression", ["x"], fmi_type, start_values={"p": 2.0})
    check(r, "x", lambda t: 4 * np.exp(-t))


@BOTH
def test_initial_equation_on_a_state(cfmu, fmi_type):
    check(run(cfmu, "InitialEquation", ["x"], fmi_type), "x", lambda t: 3 * np.exp(-2 * t))


@BOTH
def test_steady_state_initialization(cfmu, fmi_type):
    r = run(cfmu, "SteadyState", ["x"], fmi_type)
    check(r, "x", lambda t: 4 + t - 1 + np.exp(-t))


@BOTH
def test_state_fixed_by_start_and_state_by_initial_equation(cfmu, fmi_type):
    r = run(cfmu, "SecondOrder", ["x", "v"], fmi_type)
    check(r, "x", lambda t: np.cos(t) + 0.5 * np.sin(t))
    check(r, "v", lambda t: -np.sin(t) + 0.5 * np.cos(t))


@BOTH
def test_initial_equation_on_an_algebraic_variable(cfmu, fmi_type):
    r = run(cfmu, "InitialEquationOnAlgebraic", ["x", "y"], fmi_type)
    check(r, "x", lambda t: 2 * np.exp(-t))
    check(r, "y", lambda t: 2 * np.exp(-t) + 1)


@BOTH
def test_initial_equations_solved_together(cfmu, fmi_type):
    r = run(cfmu, "ImplicitInitialSystem", ["x", "y"], fmi_type)
    check(r, "x", lambda t: 2 * np.exp(-t))
    check(r, "y", lambda t: np.exp(-t))


@BOTH
def test_parameter_with_fixed_false(cfmu, fmi_type):
    r = run(cfmu, "FreeParameter", ["x", "k"], fmi_type)
    check(r, "x", lambda t: np.exp(-3 * t))
    check(r, "k", lambda t: 3.0, 1e-9)


@BOTH
def test_fixed_false_parameter_follows_other_parameters(cfmu, fmi_type):
    r = run(cfmu, "FreeParameterFromParameter", ["b", "y"], fmi_type)
    check(r, "y", lambda t: 5 * t, 1e-9)
    r = run(cfmu, "FreeParameterFromParameter", ["b", "y"], fmi_type, start_values={"a": 3.0})
    check(r, "b", lambda t: 10.0, 1e-9)
    check(r, "y", lambda t: 10 * t, 1e-9)


@BOTH
def test_calculated_parameters(cfmu, fmi_type):
    check(run(cfmu, "CalculatedParameters", ["x"], fmi_type), "x", lambda t: 8 * t, 1e-9)
    r = run(cfmu, "CalculatedParameters", ["x"], fmi_type, start_values={"a": 1.0})
    check(r, "x", lambda t: 4 * t, 1e-9)


@BOTH
def test_state_without_fixed_starts_at_its_start(cfmu, fmi_type):
    check(run(cfmu, "DefaultStartOfState", ["x"], fmi_type), "x", lambda t: 5 + t, 1e-9)


@BOTH
def test_initial_is_true_only_during_initialization(cfmu, fmi_type):
    r = run(cfmu, "InitialCall", ["w", "y"], fmi_type)
    check(r, "w", lambda t: 7.0, 1e-12)
    for t in T[1:]:
        assert at(r, t, "y") == pytest.approx(t, abs=1e-9)


def test_over_determined_initialization_is_an_error(tmp_path):
    with pytest.raises(ModelError) as exc:
        export(MO, "Initialization.OverDetermined", tmp_path)
    assert f"{MO}:{line_of('x = 2; // too many')}:" in str(exc.value)


def test_initial_algorithm_is_refused(tmp_path):
    with pytest.raises(UnsupportedConstruct) as exc:
        export(MO, "Initialization.InitialAlgorithm", tmp_path)
    msg = str(exc.value)
    assert f"{MO}:{line_of('// initial algorithm')}:" in msg
    assert "unsupported construct: initial algorithm" in msg


# 8.6: "All variables declared as parameter having fixed = false are treated as unknowns
# during the initialization phase"; a parameter bound to such a parameter (its binding is a
# parameter equation) therefore gets its value only from that phase: before, the exporter
# evaluated the bindings before the initial equations and gave 0 (a silently wrong FMU).
@BOTH
def test_parameters_bound_to_a_free_parameter(cfmu, fmi_type):
    r = run(cfmu, "BoundToFreeParameter", ["x", "z", "q", "r", "g.k", "g.y"], fmi_type)
    for t in T:
        assert at(r, t, "q") == pytest.approx(6.0)
        assert at(r, t, "r") == pytest.approx(7.0)
        assert at(r, t, "g.k") == pytest.approx(3.0)
        assert at(r, t, "g.y") == pytest.approx(3.0)
        assert at(r, t, "z") == pytest.approx(7.0 * t, abs=1e-12)
    check(r, "x", lambda t: np.exp(-6 * t))


@BOTH
def test_an_initial_equation_reads_a_binding_of_a_free_parameter(cfmu, fmi_type):
    r = run(cfmu, "FreeParameterThroughBinding", ["x", "b"], fmi_type)
    check(r, "x", lambda t: 3 * np.exp(-t))
    assert at(r, 0.5, "b") == pytest.approx(3.0)


def test_a_size_from_a_free_parameter_is_refused(tmp_path):
    with pytest.raises((UnsupportedConstruct, ModelError)) as ei:
        export(MO, "Initialization.FreeParameterSizesArray", tmp_path)
    assert f"{MO}:" in str(ei.value)
