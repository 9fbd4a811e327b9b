"""String values: the String type (4.9), concatenation (3.6.1), String() of Boolean,
Integer, Real and enumeration values with minimumLength, leftJustified, significantDigits
and format (3.7.1), relations between Strings (3.5). A String component is translated when
its value is known at export (a binding or one equation); String() of an Integer or Boolean
variable compared with a text is the comparison of the value whose text it is. String
values that change during simulation are refused. References: Python's % formatting, the
C printf conventions the specification names."""
import pytest

from conformance_helpers import BOTH, assert_refused, at, simulate
from pyharness.exporter.errors import ModelError, UnsupportedConstruct

MO = "Strings.mo"
T = [0.0, 0.25, 0.75, 1.0]


def run(cfmu, cls, names, fmi_type):
    return simulate(cfmu(MO, f"Strings.{cls}"), names, stop=1.0, dt=0.25, fmi_type=fmi_type)


@BOTH
def test_values_known_at_export(cfmu, fmi_type):
    expected = {"concatenated": "Testing" + " " + "modelica" == "Testing modelica",
                "others": True, "ordered": "abc" < "abd",
                "real6": "%.6g" % 111.222 == "111.222",
                "real4": "%.4g" % 3.14159265 == "3.142",
                "formatted": "%2.6f" % 5.2353535345 == "5.235354",
                "integer": True, "padded": "%6d" % 1138 == "  1138",
                "boolean": True, "wrong": False}
    assert all(v for k, v in expected.items() if k != "wrong")
    r = run(cfmu, "Values", list(expected), fmi_type)
    for name, value in expected.items():
        assert bool(at(r, 1.0, name)) == value, name


@BOTH
def test_string_of_integer_and_boolean_variables(cfmu, fmi_type):
    r = run(cfmu, "OfVariables", ["isTwelve", "notSeven", "isTrue"], fmi_type)
    for t in T:
        n = 7 if t < 0.5 else 12
        assert bool(at(r, t, "isTwelve")) == (str(n) == "12")
        assert bool(at(r, t, "notSeven")) == (str(n) != "7")
        assert bool(at(r, t, "isTrue")) == (t > 0.5)


@pytest.mark.parametrize("cls, marker, kind, what", [
    ("RealOfVariable", 'assert(String(x) <> "-1"', UnsupportedConstruct,
     "unsupported construct: String() of a Real"),
    ("Changing", 'Boolean b = s == "tick";', UnsupportedConstruct,
     "unsupported construct: String variable s that changes"),
    ("NoEquation", "    String s;", ModelError, "has no equation"),
    ("IntegerDigits", "String(3, significantDigits = 2)", ModelError, "only allowed for a Real"),
])
def test_refused_and_rejected(tmp_path, cls, marker, kind, what):
    assert_refused(tmp_path, MO, f"Strings.{cls}", marker, kind, what)
