"""Specification chapter 9 (connectors and connections): connect takes connector references
of the form c or m.c (9.1); connector components are not parameters; matched variables have
the same type, size, variability and causality; a connection set of causal variables has
exactly one source -- one inside output or one public outside input (9.3); a protected
connector is not reached by dot notation (4.1). Each invalid model is refused with file:line
and the rule; its valid neighbour is built."""
from rejected_helpers import assert_rejected, cases

MO, PKG = "RejectedConnections.mo", "RejectedConnections"


@cases(
    ("TwoInsideOutputs", "OutputToInput", ["more than one source", "a.y", "b.y",
                                           "MLS 9.3"]),
    ("OutsideInputAndInsideOutput", "OutsideInputToInsideInput",
     ["more than one source", "outside input", "inside output", "MLS 9.3"]),
    ("TwoSourcesIndirect", "OneSourceIndirect", ["more than one source", "MLS 9.3"]),
    ("TwoOutsideInputs", "OneOutsideInput", ["more than one source", "t.u1", "t.u2",
                                             "MLS 9.3"]),
    ("InputsWithoutSource", "InputsWithSource", ["without a source", "MLS 9.3"]),
    ("ConnectNonConnector", "ConnectConnectors", ["'x'", "not a connector", "MLS 9.1"]),
    ("ConnectDeepReference", "ConnectComponentConnectors",
     ["a.b.c1", "form c or m.c", "MLS 9.1"]),
    ("ParameterConnector", "InputConnector", ["connector component k", "parameter",
                                              "MLS 9.3"]),
    ("ParameterToVariable", "VariableToVariable", ["'x'", "parameter", "MLS 9.3"]),
    ("CausalToNonCausal", "CausalToCausal", ["'x'", "causal", "MLS 9.3"]),
    ("IntegerToReal", "RealToReal", ["Integer", "Real", "primitive type", "MLS 9.3"]),
    ("DifferentSizes", "SameSizes", ["sizes [2] and [3]", "MLS 9.3"]),
    ("ProtectedConnector", "PublicConnector", ["h.priv", "protected", "MLS 4.1"]),
    ("ModifyExpandable", "ConnectExpandable", ["bus(x)", "potentially", "MLS 9.1.3"]),
)
def test_connection_rule_rejected_and_neighbour_built(cfmu, tmp_path, bad, good, words):
    assert_rejected(MO, PKG, bad, words, tmp_path)
    assert cfmu(MO, f"{PKG}.{good}").endswith(".fmu")
