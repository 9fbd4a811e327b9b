"""Specification chapter 8 (equations): conditions of if-equations (8.3.4), when-equations
(8.3.5) and assert (8.3.7) are Boolean; reinit is only used in a when-equation and on a
continuous-time Real state, not a parameter (8.3.6). Each invalid model is refused with
file:line and the rule; its valid neighbour is built."""
from rejected_helpers import assert_rejected, cases

MO, PKG = "RejectedEquations.mo", "RejectedEquations"


@cases(
    ("IfEquationRealCondition", "IfEquationBooleanCondition",
     ["if-equation condition is a Real", "MLS 8.3.4"]),
    ("IfEquationIntegerParameter", "IfEquationIntegerRelation",
     ["if-equation condition is an Integer", "MLS 8.3.4"]),
    ("WhenIntegerCondition", "WhenBooleanCondition", ["when-condition is an Integer",
                                                      "MLS 8.3.5"]),
    ("ReinitParameter", "ReinitState", ["reinit(e", "parameter", "MLS 8.3.6"]),
    ("ReinitNonState", "ReinitDifferentiated", ["reinit(x", "not a state", "MLS 8.3.6"]),
    ("ReinitOutsideWhen", "ReinitDifferentiated", ["outside a when-equation", "MLS 8.3.6"]),
    ("AssertIntegerCondition", "AssertBooleanCondition", ["assert condition", "Integer",
                                                          "MLS 8.3.7"]),
    ("AssertNonStringMessage", "AssertBooleanCondition", ["assert message", "Integer",
                                                          "MLS 8.3.7"]),
)
def test_equation_rule_rejected_and_neighbour_built(cfmu, tmp_path, bad, good, words):
    assert_rejected(MO, PKG, bad, words, tmp_path)
    assert cfmu(MO, f"{PKG}.{good}").endswith(".fmu")
