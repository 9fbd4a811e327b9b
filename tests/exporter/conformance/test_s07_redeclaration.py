"""Specification chapter 7.3 (redeclaration): a replaceable component or class replaced by
'redeclare' in a modification or as an element; the constraining type (7.3.2), whose
modifiers (the constrainedby clause's, else the original declaration's) apply to every
later redeclaration while the modifiers of a replaced redeclaration do not; the prefixes and
dimensions a redeclaration inherits (7.3); 'redeclare model extends' (7.3.1); and the
restrictions of 7.3.4 and 7.3.2, each refused with file:line. References: the values the
rules select, with v = x*time, w = y*time, y = k*time + c written out."""
import pytest

from conformance_helpers import BOTH, assert_refused, at, simulate
from pyharness.exporter.errors import ModelError

MO = "Redeclarations.mo"
P = "Redeclarations"


def run(cfmu, cls, names, fmi_type):
    return simulate(cfmu(MO, f"{P}.{cls}"), names, stop=1.0, dt=0.5, fmi_type=fmi_type)


def check_linear(r, expected):
    """expected: {name: (value at t, or slope s for s*t)}; slopes given as ('*t', s)."""
    for t in (0.0, 0.5, 1.0):
        for name, want in expected.items():
            value = want[1] * t if isinstance(want, tuple) else want
            assert at(r, t, name) == pytest.approx(value), (name, t)


@BOTH
@pytest.mark.parametrize("cls, comp, x, y", [
    # the 7.3.2 example: Wider a(y = 2) with the original's x = 1
    ("Merged", "a", 1, 2),
    # constrainedby Base(x = 5) overrides Wider's default x = 3.5
    ("Constrained", "b", 5, 1),
    # the redeclaration keeps the constrainedby x = 5, not the replaced b(y = 1)
    ("ConstrainedRedeclared", "b", 5, 4),
    # 'redeclare Wider a(y = 6)' as an element of a class extending Holder
    ("ElementRedeclare", "a", 1, 6),
])
def test_component_redeclaration_and_constraining_modifiers(cfmu, fmi_type, cls, comp, x, y):
    r = run(cfmu, cls, [f"{comp}.{n}" for n in ("x", "y", "v", "w")], fmi_type)
    check_linear(r, {f"{comp}.x": x, f"{comp}.y": y, f"{comp}.v": ("*t", x),
                     f"{comp}.w": ("*t", y)})


@BOTH
def test_redeclaration_inherits_prefixes_and_dimensions(cfmu, fmi_type):
    """'redeclare Real p = {3, 4}' of 'replaceable parameter Real p[2]' is a parameter
    vector of two elements (7.3: groups of prefixes and the dimensions left out are kept)."""
    r = run(cfmu, "PrefixesKept", ["i.p[1]", "i.p[2]", "i.q"], fmi_type)
    check_linear(r, {"i.p[1]": 3, "i.p[2]": 4, "i.q": 7})


@BOTH
@pytest.mark.parametrize("cls, expected", [
    # Part = Offset(c = 3): the original declaration's k = 100 stays (7.3.2 example)
    ("Circuit2", {"p.k": 100, "p.c": 3, "p.y": None}),
    # Part = Scale(k = 7): the c = 3 of the replaced redeclaration is not inherited
    ("Circuit3", {"p.k": 7, "p.y": None}),
    # redeclare model extends Part: Scale(k = 100) plus z = 2*y
    ("ClassExtends", {"p.k": 100, "p.y": None, "p.z": None}),
])
def test_class_redeclaration(cfmu, fmi_type, cls, expected):
    r = run(cfmu, cls, list(expected), fmi_type)
    k, c = expected["p.k"], expected.get("p.c", 0)
    for t in (0.0, 0.5, 1.0):
        assert at(r, t, "p.k") == k
        assert at(r, t, "p.y") == pytest.approx(k * t + c)
        if "p.z" in expected:
            assert at(r, t, "p.z") == pytest.approx(2 * (k * t + c))
        if "p.c" in expected:
            assert at(r, t, "p.c") == c


@pytest.mark.parametrize("cls, marker, words", [
    ("NotReplaceable", "// not replaceable", ["not replaceable", "7.3.4"]),
    ("FinalElement", "// final element", ["final", "7.3.4"]),
    ("ConstantElement", "// constant element", ["constant", "7.3.4"]),
    ("NotSubtype", "// lacks x and v", ["not a subtype", "'x'", "7.3.2"]),
    ("WrongDims", "// dimensions", ["dimensions", "7.3.2"]),
    ("Twice", "// redeclared twice", ["without 'replaceable'", "7.3.4"]),
    ("ExtendsFixed", "// Part is not replaceable", ["class extends Part", "7.3.1"]),
])
def test_invalid_redeclaration_is_an_error(tmp_path, cls, marker, words):
    msg = assert_refused(tmp_path, MO, f"{P}.{cls}", marker, ModelError)
    for w in words:
        assert w in msg, msg
