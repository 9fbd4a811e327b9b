"""Specification section 6.7 (type compatible expressions) with 10.6.13 (standard type
coercion: an Integer expression may stand where a Real one is required, never the reverse),
4.4.2.1 (declaration equations) and 12.4.1 (function arguments): a model that gives a Real
to an Integer, a non-Boolean to a Boolean or mixes Booleans with numbers is refused with
file:line and the rule; its valid neighbour is built."""
from rejected_helpers import assert_rejected, cases

MO, PKG = "RejectedTypes.mo", "RejectedTypes"


@cases(
    ("IntegerBoundToReal", "IntegerBoundToInteger", ["Integer", "Real", "MLS 4.4.2.1",
                                                     "MLS 10.6.13"]),
    ("IntegerParameterBoundToReal", "RealParameterBoundToInteger",
     ["parameter n (Integer)", "Real", "MLS 4.4.2.1"]),
    ("IntegerEquationReal", "IntegerEquationDiscrete", ["Integer variable i", "Real",
                                                        "MLS 10.6.13"]),
    ("IntegerWhenReal", "IntegerWhenInteger", ["Integer variable i", "MLS 10.6.13"]),
    ("BooleanEquationReal", "BooleanEquationRelation", ["Boolean", "Real", "MLS 6.7"]),
    ("RealBoundToBoolean", "RealBoundToIfExpression", ["(Real)", "Boolean", "MLS 4.4.2.1"]),
    ("IntegerStartReal", "IntegerStartInteger", ["attribute start of i", "MLS 6.7"]),
    ("IntegerInputGivenReal", "IntegerInputGivenInteger", ["input n of twice", "Real",
                                                           "MLS 12.4.1"]),
    ("IfBranchesIncompatible", "IfBranchesNumeric", ["Integer", "Boolean", "MLS 6.7"]),
    ("ArrayElementsIncompatible", "ArrayElementsNumeric", ["Real", "Boolean", "MLS 6.7"]),
)
def test_type_error_rejected_and_neighbour_built(cfmu, tmp_path, bad, good, words):
    assert_rejected(MO, PKG, bad, words, tmp_path)
    assert cfmu(MO, f"{PKG}.{good}").endswith(".fmu")
