"""Specification chapters 11 (statements) and 12 (functions): conditions of if-, while- and
when-statements are Boolean (11.2.6, 11.2.3, 11.2.7); parameters are not assigned
(11.2.1.2); an assignment respects types (6.7) and variabilities (3.8); a function's public
components are inputs or outputs, its inputs are read-only, it does not use der() and is
not partial when called (12.2). Each invalid model is refused with file:line and the rule;
its valid neighbour is built."""
from rejected_helpers import assert_rejected, cases

MO, PKG = "RejectedAlgorithms.mo", "RejectedAlgorithms"


@cases(
    ("IfStatementIntegerCondition", "IfStatementBooleanCondition",
     ["if-statement condition", "Integer", "MLS 11.2.6"]),
    ("WhileIntegerCondition", "WhileBooleanCondition", ["while condition", "Integer",
                                                        "MLS 11.2.3"]),
    ("WhenStatementRealCondition", "WhenStatementBooleanCondition",
     ["when-condition", "Real", "MLS 11.2.7"]),
    ("AssignParameter", "AssignVariable", ["assignment to the parameter p", "MLS 11.2.1.2"]),
    ("AssignRealToInteger", "AssignIntegerToInteger", ["variable i (Integer)", "Real",
                                                       "MLS 6.7"]),
    ("AssignContinuousToDiscrete", "AssignDiscreteToDiscrete",
     ["discrete-time Boolean b", "continuous-time", "MLS 3.8"]),
    ("FunctionPublicLocal", "FunctionProtectedLocal",
     ["function withLocal", "c", "neither input nor output", "MLS 12.2"]),
    ("FunctionAssignsInput", "FunctionAssignsLocal",
     ["function assignsInput", "input a", "MLS 12.2"]),
    ("FunctionUsesDer", "FunctionWithoutDer", ["der()", "function derivative", "MLS 12.2"]),
    ("PartialFunctionCalled", "CompleteFunctionCalled", ["partial function", "draft",
                                                         "MLS 12.2"]),
    ("IntegerOutputAssignedReal", "IntegerOutputAssignedInteger",
     ["n of halves (Integer)", "Real", "MLS 6.7"]),
)
def test_statement_rule_rejected_and_neighbour_built(cfmu, tmp_path, bad, good, words):
    assert_rejected(MO, PKG, bad, words, tmp_path)
    assert cfmu(MO, f"{PKG}.{good}").endswith(".fmu")
