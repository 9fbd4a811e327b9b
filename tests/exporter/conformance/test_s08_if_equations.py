"""Specification 8.3.4 (if-equations): 'if-equations which do not have exclusively evaluable
expressions as switching conditions shall have the same number of equations in each branch'.
An evaluable condition (parameters, constants) selects its branch at export, whatever the
sizes, and its parameters become structural (constants of the FMU, not tunable); a condition
that changes during simulation keeps the equations conditional; a parameter computed by the
initial equations (fixed = false) is not evaluable. References: the branch the rule selects,
in closed form."""
import fmpy
import pytest

from conformance_helpers import BOTH, at, export, line_in, simulate
from pyharness.exporter.errors import ModelError

MO = "IfEquations.mo"
T = [0.0, 0.25, 0.5, 0.75, 1.0]


def line_of(text):
    return line_in(MO, text)


def variables(path):
    return {v.name: v for v in fmpy.read_model_description(path).modelVariables}


def run(cfmu, cls, names, fmi_type):
    path = cfmu(MO, f"IfEquations.{cls}")
    return path, simulate(path, names, stop=1.0, dt=0.25, fmi_type=fmi_type)


@BOTH
def test_parameter_condition_selects_a_branch(cfmu, fmi_type):
    path, r = run(cfmu, "ParameterCondition", ["x"], fmi_type)
    for t in T:
        assert at(r, t, "x") == pytest.approx(1 + t)
    b = variables(path)["b"]
    assert (b.causality, b.variability) == ("local", "constant")   # structural


@BOTH
def test_evaluable_condition_with_branches_of_different_sizes(cfmu, fmi_type):
    path, r = run(cfmu, "ParameterSizes", ["x", "y"], fmi_type)
    for t in T:
        assert at(r, t, "x") == 1 and at(r, t, "y") == pytest.approx(2 * t)
    n = variables(path)["n"]
    assert (n.causality, n.variability, int(n.start)) == ("local", "constant", 2)


@BOTH
def test_condition_of_an_expression_of_parameters(cfmu, fmi_type):
    """c = b or false with b a parameter: c is a parameter expression in value but a
    variable by declaration (Boolean c without prefix), so the equations stay
    conditional; both are right, and x = time."""
    _, r = run(cfmu, "NotParameter", ["x"], fmi_type)
    for t in T:
        assert at(r, t, "x") == pytest.approx(t)


@BOTH
def test_condition_that_changes_keeps_the_equations_conditional(cfmu, fmi_type):
    _, r = run(cfmu, "VariableCondition", ["x", "y"], fmi_type)
    for t in (0.0, 0.25, 0.75, 1.0):        # (at 0.5 itself the event has switched)
        late = t > 0.5
        assert at(r, t, "x") == (1 if late else 2), t
        assert at(r, t, "y") == pytest.approx(t if late else -t), t


@BOTH
def test_evaluable_condition_before_one_that_changes(cfmu, fmi_type):
    path, r = run(cfmu, "MixedConditions", ["x"], fmi_type)
    for t in (0.0, 0.25, 0.75, 1.0):
        assert at(r, t, "x") == (1 if t > 0.5 else 2), t
    assert variables(path)["off"].variability == "constant"


def test_branches_of_different_sizes_under_a_changing_condition_are_an_error(tmp_path):
    with pytest.raises(ModelError) as exc:
        export(MO, "IfEquations.VariableSizes", tmp_path)
    msg = str(exc.value)
    assert f"{MO}:{line_of('// sizes differ')}:" in msg, msg
    assert "8.3.4" in msg and "different numbers of equations" in msg, msg


@BOTH
def test_parameter_computed_at_initialization_is_not_evaluated_at_export(cfmu, fmi_type):
    """p is 2 after initialization (its start, 0, would select the else-branch)."""
    _, r = run(cfmu, "FixedFalseCondition", ["x", "p"], fmi_type)
    for t in T:
        assert at(r, t, "p") == pytest.approx(2)
        assert at(r, t, "x") == 1, t


@BOTH
def test_conditions_are_evaluated_in_order(cfmu, fmi_type):
    """8.3.4: 'evaluating the conditions of the if- and elseif-clauses sequentially until a
    condition that evaluates to true is found': i == 4 holds, so neverCalled() (whose
    assert would fail) is not evaluated, and the else-less if has one equation."""
    _, r = run(cfmu, "EvaluationOrder", ["x"], fmi_type)
    for t in T:
        assert at(r, t, "x") == pytest.approx(3 * t)
