"""Specification chapter 5 (scoping, name lookup) and 7.1 (the base class of an extends-clause
is looked up in the extending class): base classes declared in the class itself, a package
that extends a class it declares, constants found through enclosing and inherited classes;
a lookup that fails names what is missing; valid Modelica that is not translated is refused
as an unsupported construct. References: closed forms and the rules' text."""
import pytest

from conformance_helpers import BOTH, assert_refused, at, line_in, simulate
from pyharness.exporter.errors import ModelError, UnsupportedConstruct

MO = "Lookup.mo"
T = [0.0, 0.5, 1.0]


def line_of(text):
    return line_in(MO, text)


def refused(tmp_path, cls, marker, kind):
    return assert_refused(tmp_path, MO, f"Lookup.{cls}", marker, kind)


@BOTH
def test_base_class_declared_in_the_extending_class(cfmu, fmi_type):
    """7.1: 'The name of the base class is looked up in the partially flattened enclosing
    class' -- the class holding the extends-clause, so 'extends Own' finds its own local
    class Own, also while other names (Gain) are looked up through LocalBase; the file's
    package itself extends Icons.TestPackage, declared inside it."""
    r = simulate(cfmu(MO, "Lookup.LocalBase"), ["x", "y", "gn.k"], stop=1.0, dt=0.5,
                 fmi_type=fmi_type)
    for t in T:
        assert at(r, t, "x") == pytest.approx(2 * t)
        assert at(r, t, "y") == pytest.approx(2 * t + 1)
        assert at(r, t, "gn.k") == 3


@BOTH
def test_constants_of_enclosing_and_inherited_classes(cfmu, fmi_type):
    """Derived.c: c is inherited by the package Derived from Base (5.3.2, the rest of a
    composite name is looked up among the elements of the class, inherited ones included);
    g: a constant of the enclosing package (5.3.1); .Lookup.Derived.c: looked up from the
    unnamed top class (5.3.3)."""
    r = simulate(cfmu(MO, "Lookup.Constants"), ["a", "b", "c"], stop=1.0, dt=0.5,
                 fmi_type=fmi_type)
    for t in T:
        assert at(r, t, "a") == pytest.approx(2 * t)
        assert at(r, t, "b") == pytest.approx(9.5 * t)
        assert at(r, t, "c") == pytest.approx(2 * t)


def test_variable_of_an_enclosing_class_is_an_error(tmp_path):
    """5.3.1: 'Reference to variables successfully looked up in an enclosing class is only
    allowed for variables declared as constant.'"""
    msg = refused(tmp_path, "EnclosingVariable", "// not a constant", ModelError)
    assert "'p'" in msg and "constant" in msg and "5.3.1" in msg, msg


def test_unknown_class_names_the_missing_class(tmp_path):
    """The lookup walks Lookup, which extends Icons.TestPackage: the error names Missing,
    not the base class."""
    msg = refused(tmp_path, "MissingClass", "// missing class", ModelError)
    assert "'Missing'" in msg, msg
    assert "TestPackage" not in msg, msg


def test_unknown_member_names_the_missing_part(tmp_path):
    msg = refused(tmp_path, "MissingMember", "// missing member", ModelError)
    assert "no class 'Nope' in Lookup.Derived" in msg, msg


def test_class_used_as_a_value_is_an_error(tmp_path):
    msg = refused(tmp_path, "ClassAsValue", "// a package as a value", ModelError)
    assert "'Base' is a class" in msg, msg


@pytest.mark.parametrize("cls, marker, what", [
    ("BuiltinNotTranslated", "// built-in", "built-in terminal()"),
])
def test_valid_lookups_not_translated_are_refused(tmp_path, cls, marker, what):
    """terminal() (3.7.4) is valid Modelica the exporter refuses, naming the construct."""
    msg = refused(tmp_path, cls, marker, UnsupportedConstruct)
    assert "unsupported construct" in msg and what in msg, msg


@BOTH
def test_function_looked_up_through_a_component(cfmu, fmi_type):
    """5.3.2: in a call, a.f names the function f of the class of the scalar component a
    (x = 2*time)."""
    r = simulate(cfmu(MO, "Lookup.FunctionThroughComponent"), ["x"], stop=1.0, dt=0.5,
                 fmi_type=fmi_type)
    for t in T:
        assert at(r, t, "x") == pytest.approx(2 * t)


@BOTH
def test_type_as_range(cfmu, fmi_type):
    """The type Boolean as a for-range (11.2.2.1): the body runs for false and for true."""
    r = simulate(cfmu(MO, "Lookup.TypeAsRange"), ["x"], stop=0.5, dt=0.25, fmi_type=fmi_type)
    assert at(r, 0.5, "x") == 2
