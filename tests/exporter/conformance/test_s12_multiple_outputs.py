"""Specification 12.4.3 (output formal parameters) with 8.3.1 and 11.2.1.1: 'It is possible to
omit left-hand side component references and/or truncate the left-hand side list in order to
discard outputs from a function call', as in '(ev, , vl) = eigen(A)' and '(out1, , out3) :=
function_name(...)'; 'a function with n results needs m <= n receiving variables'; the list
holds component references. Reference: three(u) = (u, 2u, 3u)."""
import pytest

from conformance_helpers import BOTH, at, export, line_in, simulate
from pyharness.exporter.errors import ModelError

MO = "MultipleOutputs.mo"
T = [0.0, 0.5, 1.0]


def line_of(text):
    return line_in(MO, text)


@BOTH
def test_omitted_outputs_in_equations(cfmu, fmi_type):
    r = simulate(cfmu(MO, "MultipleOutputs.OmittedInEquations"), ["a", "c", "d", "e", "g"],
                 stop=1.0, dt=0.5, fmi_type=fmi_type)
    for t in T:
        assert at(r, t, "a") == pytest.approx(t) and at(r, t, "c") == pytest.approx(3 * t)
        assert at(r, t, "d") == pytest.approx(1 + t)
        assert at(r, t, "e") == pytest.approx(2 * (1 + t))
        assert at(r, t, "g") == pytest.approx(4 * t)


@BOTH
def test_omitted_outputs_in_statements(cfmu, fmi_type):
    r = simulate(cfmu(MO, "MultipleOutputs.OmittedInStatements"), ["p", "q", "x[1]", "x[2]"],
                 stop=1.0, dt=0.5, fmi_type=fmi_type)
    for t in T:
        assert at(r, t, "p") == pytest.approx(t) and at(r, t, "q") == pytest.approx(3 * t)
        assert at(r, t, "x[2]") == pytest.approx(2 * (1 + t))
        assert at(r, t, "x[1]") == pytest.approx(3 * (1 + t))


@pytest.mark.parametrize("cls, marker, what", [
    ("TooManyResults", "// four results", "4 results"),
    ("NotAReference", "// an expression", "component references"),
])
def test_invalid_result_lists_are_errors(tmp_path, cls, marker, what):
    with pytest.raises(ModelError) as exc:
        export(MO, f"MultipleOutputs.{cls}", tmp_path)
    msg = str(exc.value)
    assert f"{MO}:{line_of(marker)}:" in msg and what in msg and "12.4.3" in msg, msg
