"""Specification section 4.4.5 (conditional component declaration): ``C c if b`` with b a
scalar Boolean parameter expression; when b is false the component is removed, with the
connect-equations that name it and the modifiers that reach it; a conditional component is
only modified or connected. References: Kirchhoff's current law written by hand for a ramp
source and one or two resistive loads."""
import fmpy
import pytest

from conformance_helpers import BOTH, assert_refused, at, simulate
from pyharness.exporter.errors import ModelError

MO = "Conditional.mo"
T = [0.0, 0.5, 1.0]


def run(cfmu, cls, names, fmi_type):
    return simulate(cfmu(MO, f"Conditional.{cls}"), names, stop=1.0, dt=0.5,
                    fmi_type=fmi_type)


@pytest.mark.parametrize("cls, conductance", [("Circuit", 1 / 2), ("CircuitWithSecond",
                                                                    1 / 2 + 1 / 4)])
@BOTH
def test_removed_component_and_its_connection(cfmu, fmi_type, cls, conductance):
    r = run(cfmu, cls, ["s.p.v", "s.p.i", "l1.p.i"], fmi_type)
    for t in T:
        v = 1.0 * t
        assert at(r, t, "l1.p.i") == pytest.approx(v / 2, abs=1e-12)
        # the flow sum of the connection set: s.p.i + l1.p.i (+ l2.p.i) = 0
        assert at(r, t, "s.p.i") == pytest.approx(-conductance * v, abs=1e-12)
    names = {v.name for v in fmpy.read_model_description(cfmu(MO, f"Conditional.{cls}"))
             .modelVariables}
    assert ("l2.p.i" in names) == (cls == "CircuitWithSecond")


@pytest.mark.parametrize("cls, present, absent, slope", [
    ("Variables", "x", "y", 2.0), ("ModifiedRemoved", "v.y", "v.x", 3.0)])
@BOTH
def test_variable_exists_only_when_its_condition_holds(cfmu, fmi_type, cls, present, absent,
                                                       slope):
    path = cfmu(MO, f"Conditional.{cls}")
    names = {v.name for v in fmpy.read_model_description(path).modelVariables}
    assert present in names and absent not in names
    r = simulate(path, [present], stop=1.0, dt=0.5, fmi_type=fmi_type)
    for t in T:
        assert at(r, t, present) == pytest.approx(slope * t, abs=1e-12)


@pytest.mark.parametrize("cls, marker, what", [
    ("UsedInEquation", "    x = time;", "may only be modified or connected"),
    ("TimeVaryingCondition", "Real x = 1 if b;", "not a parameter expression"),
    ("IntegerCondition", "Real x = 1 if n;", "not a Boolean expression"),
])
def test_invalid_condition_or_use_is_rejected(tmp_path, cls, marker, what):
    assert_refused(tmp_path, MO, f"Conditional.{cls}", marker, ModelError,
                   f"{what} (MLS 4.4.5 Conditional Component Declaration)")
