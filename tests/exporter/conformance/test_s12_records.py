"""Records (specification 4.7, 12.6, 10.6.1 for equations, 9.3.1 for connectors): record
components and their modifiers, the implicit record constructor (positional, named and
default arguments; constants are not inputs), record bindings and fieldwise record
equations, type prefixes of a record component applied to its fields (4.4.2.2), connectors
with record elements; and what is refused: wrong constructor calls, an unbalanced record
connector, a modified final element, inner elements of a record, records used as function
arguments (not translated). References: the field values written out from the rules, in
closed form of time."""
import pytest

from conformance_helpers import BOTH, assert_refused, at, simulate
from pyharness.exporter.errors import ModelError, UnsupportedConstruct

MO = "Records.mo"
P = "Records"
TIMES = (0.0, 0.5, 1.0)


def run(cfmu, cls, expected, fmi_type):
    """expected: {name: f(t)}; checks every name at TIMES."""
    r = simulate(cfmu(MO, f"{P}.{cls}"), list(expected), stop=1.0, dt=0.5, fmi_type=fmi_type)
    for t in TIMES:
        for name, f in expected.items():
            assert at(r, t, name) == pytest.approx(f(t)), (name, t)


@BOTH
def test_record_components_and_field_access(cfmu, fmi_type):
    run(cfmu, "Fields", {"p.x": lambda t: 2 * t, "p.y": lambda t: 0.0,
                         "q.x": lambda t: t, "q.y": lambda t: 3.0,
                         "s": lambda t: 2 * t + 3}, fmi_type)


@BOTH
def test_record_constructor_arguments(cfmu, fmi_type):
    """Point(time, 4), Point(y = 5, x = 2*time), Point(3*time) with the default y = 0, and
    Gains(3): d from its default 0.5, the constant c = 10 not an input (12.6)."""
    run(cfmu, "Constructor", {"p.x": lambda t: t, "p.y": lambda t: 4.0,
                              "q.x": lambda t: 2 * t, "q.y": lambda t: 5.0,
                              "r.x": lambda t: 3 * t, "r.y": lambda t: 0.0,
                              "u": lambda t: 3 * t + 0.5 + 10}, fmi_type)


@BOTH
def test_record_equations_are_fieldwise(cfmu, fmi_type):
    run(cfmu, "Equations", {"p.u": lambda t: t, "p.v": lambda t: 2 * t,
                            "q.u": lambda t: t, "q.v": lambda t: 2 * t,
                            "s.b.u": lambda t: t, "s.b.v": lambda t: 2 * t,
                            "s.a.u": lambda t: t, "s.a.v": lambda t: 1.0,
                            "m.u": lambda t: t, "m.v": lambda t: 1.0}, fmi_type)


@BOTH
def test_parameter_prefix_applies_to_the_fields(cfmu, fmi_type):
    run(cfmu, "ParameterRecord", {"p.x": lambda t: 1.5, "p.y": lambda t: 2.5,
                                  "z": lambda t: 4.0 * t}, fmi_type)


def test_parameter_record_fields_are_parameters(cfmu):
    from fmpy import read_model_description
    md = read_model_description(cfmu(MO, f"{P}.ParameterRecord"))
    kinds = {v.name: v.causality for v in md.modelVariables}
    assert kinds["p.x"] == "parameter" and kinds["p.y"] == "parameter", kinds


@BOTH
def test_connect_through_record_elements(cfmu, fmi_type):
    """Potentials equal, flows summing to zero: the sink draws (2u, 3v), so the source's
    flows are their negatives (9.2)."""
    run(cfmu, "Connected", {"k.port.e.u": lambda t: t, "k.port.e.v": lambda t: 2 * t,
                            "k.port.f.u": lambda t: 2 * t, "k.port.f.v": lambda t: 6 * t,
                            "s.port.f.u": lambda t: -2 * t,
                            "s.port.f.v": lambda t: -6 * t}, fmi_type)


@pytest.mark.parametrize("cls, marker, words", [
    ("TooManyArguments", "// three arguments", ["3 arguments", "12.6"]),
    ("UnknownNamedArgument", "// no element z", ["'z'", "12.6"]),
    ("UnbalancedConnector", "connector Bad", ["1 flow", "9.3.1"]),
    ("FinalField", "// modifies a final element", ["final", "7.2.6"]),
])
def test_invalid_record_use_is_an_error(tmp_path, cls, marker, words):
    msg = assert_refused(tmp_path, MO, f"{P}.{cls}", marker, ModelError)
    for w in words:
        assert w in msg, msg


def test_record_element_declared_inner_is_an_error(tmp_path):
    msg = assert_refused(tmp_path, "RecordInnerElement.mo", "RecordInnerElement.UsesR",
                         "// inner in a record", ModelError)
    assert "inner" in msg and "4.7" in msg, msg


def test_record_as_a_function_argument_is_refused(tmp_path):
    msg = assert_refused(tmp_path, MO, f"{P}.RecordInput", "// record argument",
                         UnsupportedConstruct)
    assert "record" in msg, msg
