"""Specification 5.4 and 5.5 (instance hierarchy lookup of inner declarations): an outer
component is the inner component of the same name in the nearest enclosing instance, a
nearer inner shadows one above; 'inner outer' gives the elements below a new inner while
its local references are the outer one; without an inner, one of the outer's class is added
at the top of the model with a diagnostic. Refused with file:line: a modified outer, an
inner that is not a subtype of the outer, other dimensions, outers of different classes
lacking an inner. References: the values the rules select (y = g*time)."""
import pytest

from conformance_helpers import BOTH, assert_refused, at, export, simulate
from pyharness.exporter.errors import ModelError

MO = "InnerOuter.mo"
P = "InnerOuter"


@BOTH
def test_outer_is_the_nearest_inner(cfmu, fmi_type):
    r = simulate(cfmu(MO, f"{P}.World"), ["p.y", "room.p.y", "g", "room.g"], stop=1.0,
                 dt=0.5, fmi_type=fmi_type)
    for t in (0.0, 0.5, 1.0):
        assert at(r, t, "p.y") == pytest.approx(9.81 * t)
        assert at(r, t, "room.p.y") == pytest.approx(3 * t)


def test_outer_adds_no_variable(cfmu):
    """p.g is the top-level g, not a variable of its own."""
    from fmpy import read_model_description
    names = {v.name for v in read_model_description(cfmu(MO, f"{P}.World")).modelVariables}
    assert "g" in names and "room.g" in names
    assert "p.g" not in names and "room.p.g" not in names, names


@BOTH
def test_inner_outer_passes_a_new_inner_down(cfmu, fmi_type):
    """s.on = on and mine = true and false: the integrator below sees false (x = -time),
    while s's own references are the outer on = true (seen = 1)."""
    r = simulate(cfmu(MO, f"{P}.Top"), ["s.e.x", "s.seen", "s.on"], stop=1.0, dt=0.5,
                 fmi_type=fmi_type)
    for t in (0.0, 0.5, 1.0):
        assert at(r, t, "s.e.x") == pytest.approx(-t)
        assert at(r, t, "s.seen") == 1
        assert at(r, t, "s.on") == 0


def test_missing_inner_is_added_at_the_top_with_a_diagnostic(tmp_path):
    with pytest.warns(UserWarning, match="outer g has no inner declaration"):
        path = export(MO, f"{P}.NoInner", tmp_path)
    r = simulate(str(path), ["p.y", "g"], stop=1.0, dt=0.5)
    assert at(r, 1.0, "g") == 0 and at(r, 1.0, "p.y") == 0


@pytest.mark.parametrize("cls, marker, words", [
    ("Modified", "// modified outer", ["modification"]),
    ("NotSubtype", "// Integer outer", ["not a subtype", "Real is not Integer"]),
    ("OtherSize", "// three elements", ["dimensions [3]", "[2]"]),
    ("Mismatch", "// another class", ["no inner declaration", "different classes"]),
])
def test_invalid_inner_outer_is_an_error(tmp_path, cls, marker, words):
    msg = assert_refused(tmp_path, MO, f"{P}.{cls}", marker, ModelError)
    for w in words + ["5.4"]:
        assert w in msg, msg
