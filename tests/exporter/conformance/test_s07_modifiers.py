"""Specification chapter 7 (inheritance and modification) through short class definitions:
4.5.1 makes 'model B = A(x = 3)' the class 'extends A(x = 3)', so its modifier merges with the
others by 7.2.4 ('outer modifiers override inner modifiers'): the declaration's modifier over
the short class's, a short class of a short class over the inner one, an extends-clause's
modifier over the short class it extends; 7.2.6 final; the 7.2.4 example of classes inherited
from base classes. References: the values the rules select, y = x*time."""
import pytest

from conformance_helpers import BOTH, at, export, line_in, simulate
from pyharness.exporter.errors import ModelError, UnsupportedConstruct

MO = "Modifiers.mo"


def line_of(text):
    return line_in(MO, text)


EXPECTED = {"b1": 3, "c1": 5, "b2": 7, "c2": 9, "d": 3, "e": 4, "h1.a": 2, "h2.a": 8}


@BOTH
def test_outer_modifications_override_inner_ones(cfmu, fmi_type):
    names = [f"{p}.{v}" for p in EXPECTED for v in ("x", "y")]
    r = simulate(cfmu(MO, "Modifiers.Priority"), names, stop=1.0, dt=0.5, fmi_type=fmi_type)
    for p, x in EXPECTED.items():
        for t in (0.0, 0.5, 1.0):
            assert at(r, t, f"{p}.x") == x, p
            assert at(r, t, f"{p}.y") == pytest.approx(x * t), p


def test_final_modification_through_a_short_class_cannot_be_overridden(tmp_path):
    with pytest.raises(ModelError) as exc:
        export(MO, "Modifiers.FinalOverridden", tmp_path)
    msg = str(exc.value)
    # the line of the overriding modifier (its file is named by merge(), flatten.py)
    assert f":{line_of('// overrides final')}: " in msg, msg
    assert "final" in msg, msg


@BOTH
def test_classes_inherited_from_base_classes(cfmu, fmi_type):
    """The 7.2.4 example: C11 and C21 are found among the classes C3 inherits, even C21
    whose extends-clause comes after the declaration; t gets x = 3."""
    r = simulate(cfmu(MO, "Modifiers.C3"), ["t.x", "u.z"], stop=1.0, dt=0.5, fmi_type=fmi_type)
    for t in (0.0, 0.5, 1.0):
        assert at(r, t, "t.x") == 3
        assert at(r, t, "u.z") == pytest.approx(2 * t)


@pytest.mark.parametrize("cls, marker, name", [
    ("UnknownInExtends", "// no element z", "z"),
    ("UnknownInShort", "// no element w", "w"),
])
def test_modification_of_an_element_that_does_not_exist_is_an_error(tmp_path, cls, marker,
                                                                      name):
    """7.2: a modification modifies elements of the class it applies to; one naming no
    element (in an extends-clause or a short class definition) is an error, not ignored."""
    with pytest.raises(ModelError) as exc:
        export(MO, f"Modifiers.{cls}", tmp_path)
    msg = str(exc.value)
    assert f"{MO}:{line_of(marker)}:" in msg and f"'{name}'" in msg, msg


def test_modification_of_a_local_class_is_refused(tmp_path):
    """extends K(Inner(v = 4)) modifies the class Inner of K: not translated, and not
    dropped either."""
    with pytest.raises(UnsupportedConstruct) as exc:
        export(MO, "Modifiers.ClassModification", tmp_path)
    msg = str(exc.value)
    assert f"{MO}:{line_of('// modifies the class Inner')}:" in msg and "Inner" in msg, msg


@BOTH
def test_identical_inherited_duplicate_is_kept_once(cfmu, fmi_type):
    """7.1: a declaration of the flattened base class may 'be exactly identical to any element
    of the flattened enclosing class with the same name [...]. In this case, the first
    element in order is kept.'"""
    r = simulate(cfmu(MO, "Modifiers.IdenticalDuplicate"), ["x"], stop=1.0, dt=0.5,
                 fmi_type=fmi_type)
    for t in (0.0, 0.5, 1.0):
        assert at(r, t, "x") == pytest.approx(2 * t)


def test_different_inherited_duplicate_is_an_error(tmp_path):
    """7.1: '[...] Otherwise the model is incorrect.'"""
    with pytest.raises(ModelError) as exc:
        export(MO, "Modifiers.DifferentDuplicate", tmp_path)
    msg = str(exc.value)
    assert f"{MO}:{line_of('// differs from Twice.x')}:" in msg and "'x'" in msg, msg


def test_connector_extending_a_type(cfmu):
    """7.1.3: a connector may extend a type; 'connector Signal extends OutputReal' with
    OutputReal = output Real(unit = "V") is a Real output with unit V (the base prefix
    applies to the component, 4.5.1)."""
    import fmpy
    path = cfmu(MO, "Modifiers.ConnectorOfType")
    v = {x.name: x for x in fmpy.read_model_description(path).modelVariables}["s"]
    assert (v.causality, v.type, v.unit) == ("output", "Real", "V")
    for fmi_type in ("ModelExchange", "CoSimulation"):
        r = simulate(path, ["s"], stop=1.0, dt=0.5, fmi_type=fmi_type)
        assert at(r, 1.0, "s") == pytest.approx(4)
