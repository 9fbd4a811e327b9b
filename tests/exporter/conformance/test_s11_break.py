"""Specification section 11.2.4: break ends the innermost enclosing for- or while-loop and
is not allowed elsewhere. Reference: the first element above 5 of each row, by hand."""
import pytest

from conformance_helpers import BOTH, at, export, simulate
from pyharness.exporter.errors import ModelError

MO = "Break.mo"


@BOTH
def test_break_leaves_the_inner_loop(cfmu, fmi_type):
    r = simulate(cfmu(MO, "Break.InnerLoop"), ["first[1]", "first[2]", "first[3]"], stop=0.1,
                 dt=0.05, fmi_type=fmi_type)
    assert [at(r, 0.1, f"first[{j}]") for j in (1, 2, 3)] == [9, 6, 8]


def test_break_outside_a_loop_is_refused(tmp_path):
    with pytest.raises(ModelError, match=r"Break.mo:22: break outside a for- or while-loop"):
        export(MO, "Break.Outside", tmp_path)
