"""Specification section 4.9.5 (enumeration types): literals ``E.a`` of type E, ordered as
declared; ``Integer(e)`` their ordinal from 1, ``String(e)`` their name; the type as an array
dimension and a for-range (10.1, 11.2.2.1); the fallback start value min (4.9.5.1); literals
distinct and not named like an attribute; an enumeration value is neither an Integer nor a
value of another enumeration (6.7); a dimension declared by the type is indexed by its
values (10.1). In modelDescription.xml an enumeration variable is an <Enumeration> of a
<SimpleType> whose items are numbered like the ordinals (FMI 2.0 section 2.2.3).
References: the ordinals written by hand from the declaration order."""
import fmpy
import numpy as np
import pytest

from conformance_helpers import BOTH, assert_refused, at, simulate, vals
from pyharness.exporter.errors import ModelError, ModelicaSyntaxError, UnsupportedConstruct

MO = "Enumerations.mo"
T = [0.0, 0.25, 0.75, 1.0]
SMALL, MEDIUM, LARGE, XLARGE = 1, 2, 3, 4      # order of the declaration


def run(cfmu, cls, names, fmi_type, **kw):
    return simulate(cfmu(MO, f"Enumerations.{cls}"), names, stop=1.0, dt=0.25,
                    fmi_type=fmi_type, **kw)


@BOTH
def test_literals_ordinals_relations_min_max(cfmu, fmi_type):
    r = run(cfmu, "Literals", ["s", "k", "kp", "bigger", "first", "last"], fmi_type)
    for t in T:
        s = SMALL if t < 0.5 else XLARGE
        assert at(r, t, "s") == s and at(r, t, "k") == s
        assert at(r, t, "kp") == LARGE
        assert bool(at(r, t, "bigger")) == (s > MEDIUM)
        assert (at(r, t, "first"), at(r, t, "last")) == (SMALL, XLARGE)


@BOTH
def test_enumeration_parameter_is_set_by_its_ordinal(cfmu, fmi_type):
    r = run(cfmu, "Literals", ["kp"], fmi_type, start_values={"p": MEDIUM})
    assert at(r, 1.0, "kp") == MEDIUM


@BOTH
def test_type_as_dimension_and_for_range(cfmu, fmi_type):
    r = run(cfmu, "Dimension", ["x[1]", "x[2]", "x[3]", "x[4]", "y", "total"], fmi_type)
    for t in T:
        x = np.arange(1, 5) * t
        np.testing.assert_allclose(vals(r, t, "x", 4), x, atol=1e-12)
        assert at(r, t, "y") == pytest.approx(x[LARGE - 1], abs=1e-12)
        assert at(r, t, "total") == pytest.approx(x.sum(), abs=1e-12)


@BOTH
def test_start_falls_back_to_min(cfmu, fmi_type):
    r = run(cfmu, "Fallback", ["s", "t"], fmi_type)
    assert (at(r, 0.25, "s"), at(r, 0.25, "t")) == (SMALL, MEDIUM)
    assert (at(r, 0.75, "s"), at(r, 0.75, "t")) == (LARGE, SMALL)     # t = pre(s)


@BOTH
def test_string_of_a_value_compared_with_a_text(cfmu, fmi_type):
    r = run(cfmu, "ToString", ["isLarge", "constant_ok"], fmi_type)
    for t in T:
        assert bool(at(r, t, "isLarge")) == (t > 0.5)
        assert bool(at(r, t, "constant_ok"))


def test_model_description_declares_the_enumeration_type(cfmu):
    md = fmpy.read_model_description(cfmu(MO, "Enumerations.Literals"))
    st = {t.name: t for t in md.typeDefinitions}["Enumerations.Size"]
    assert st.type == "Enumeration"
    assert [(i.name, int(i.value), i.description) for i in st.items] == [
        ("small", 1, "1st"), ("medium", 2, "2nd"), ("large", 3, "3rd"), ("xlarge", 4, "4th")]
    p = next(v for v in md.modelVariables if v.name == "p")
    assert (p.type, p.declaredType.name, int(p.start)) == ("Enumeration", "Enumerations.Size",
                                                          LARGE)
    k = next(v for v in md.modelVariables if v.name == "k")
    assert k.type == "Integer"


# ------------------------------------------------------------------ rejected
@pytest.mark.parametrize("cls, marker, what", [
    ("IntegerFromLiteral", "Integer i = Size.small;", "(MLS 4.4.2.1"),
    ("OtherEnumeration", "Size s = Color.red;", "enumeration Enumerations.Size"),
    ("LiteralOutsideItsType", "Size s = small;", "unknown name 'small'"),
    ("Arithmetic", "Integer i = Size.small + 1;", "(MLS 3.4 Arithmetic Operators)"),
    ("IntegerSubscript", "Real y = x[2];", "(MLS 10.5 Indexing)"),
])
def test_invalid_use_is_rejected(tmp_path, cls, marker, what):
    assert_refused(tmp_path, MO, f"Enumerations.{cls}", marker, ModelError, what)


def test_duplicate_literal_is_rejected(tmp_path):
    assert_refused(tmp_path, "EnumDuplicateLiteral.mo", "EnumDuplicateLiteral",
                   "type E = enumeration", ModelError, "'one' appears twice")


def test_attribute_name_as_literal_is_rejected(tmp_path):
    assert_refused(tmp_path, "EnumAttributeLiteral.mo", "EnumAttributeLiteral",
                   "type E = enumeration", ModelError, "(MLS 4.9.5 Enumeration Types)")


def test_unspecified_enumeration_is_refused(tmp_path):
    assert_refused(tmp_path, "EnumUnspecified.mo", "EnumUnspecified", "type E = enumeration(:)",
                   UnsupportedConstruct, "unsupported construct: unspecified enumeration")
