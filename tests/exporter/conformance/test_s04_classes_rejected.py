"""Specification chapter 4 (classes, types and declarations) and 13.1 (packages): protected
elements are not accessed by dot notation nor modified from outside (4.1); one name, one
element (4.2); the prefixes of 4.4.2.2; constants have values (4.5.1); a when-clause does
not assign a variable of a sub-model (4.5.3); partial classes are not instantiated (4.4.2);
no other elements beside an extends from a prefixed class (4.6.2); the restrictions of
connector, block, package and record (4.7); the reserved names (4.9). Each invalid model is
refused with file:line and the rule; its valid neighbour is built."""
import pytest
from conformance_helpers import export
from rejected_helpers import assert_rejected, cases

from pyharness.exporter.errors import ModelError, UnsupportedConstruct

MO, PKG = "RejectedClasses.mo", "RejectedClasses"


@cases(
    ("ProtectedComponentAccess", "PublicComponentAccess", ["a.x", "protected", "MLS 4.1"]),
    ("ProtectedNestedAccess", "PublicNestedAccess", ["a.b.x", "protected", "MLS 4.1"]),
    ("ProtectedClassAccess", "PublicClassAccess", ["Lib.Closed", "protected", "MLS 4.1"]),
    ("ProtectedExtendsAccess", "PublicExtendsAccess", ["b.x", "protected", "MLS 4.1"]),
    ("ProtectedModified", "ProtectedModifiedInExtends", ["a.x", "protected", "modified",
                                                         "MLS 4.1"]),
    ("ComponentAndClassSameName", "ComponentAndClassDifferentNames",
     ["'x'", "component and as a class", "MLS 4.2"]),
    ("ReservedName", "UnreservedName", ["'Integer'", "reserved", "MLS 4.9"]),
    ("ParameterModelComponent", "ModelComponent", ["'parameter'", "model", "MLS 4.4.2.2"]),
    ("InputOnOutputConflict", "InputOnPlainConnector",
     ["'input'", "'output'", "element x", "MLS 4.4.2.2"]),
    ("InputOnConnectorWithFlow", "InputOnPlainConnector",
     ["'input'", "'flow'", "element f", "MLS 4.4.2.2"]),
    ("FlowBoolean", "FlowReal", ["flow variable f", "Boolean", "MLS 4.4.2.2"]),
    ("ConstantWithoutValue", "ConstantWithValue", ["constant c", "no value", "MLS 4.5.1"]),
    ("WhenAssignsSubModelVariable", "WhenAssignsOwnVariable",
     ["m.x", "when-clause", "model component", "MLS 4.5.3"]),
    ("PartialComponent", "CompleteComponent", ["partial class", "PartialSource",
                                               "MLS 4.4.2"]),
    ("PrefixedBaseWithComponent", "PlainBaseWithComponent",
     ["class with prefixes", "other elements", "MLS 4.6.2"]),
    ("ConnectorWithEquation", "ConnectorEquationOutside",
     ["connector EquationPin", "equation", "MLS 4.7"]),
    ("ConnectorWithProtected", "ConnectorAllPublic",
     ["connector SecretPin", "protected", "MLS 4.7"]),
    ("ConnectorContainsModel", "ConnectorAllPublic", ["connector ModelPin", "model",
                                                      "MLS 4.7"]),
    ("BlockConnectorWithoutDirection", "BlockConnectorsWithDirection",
     ["block Gain", "c.e", "neither input nor output", "MLS 4.7"]),
    ("PackageWithParameter", "PackageWithConstant",
     ["package Settings", "not a constant", "MLS 13.1"]),
)
def test_declaration_rule_rejected_and_neighbour_built(cfmu, tmp_path, bad, good, words):
    assert_rejected(MO, PKG, bad, words, tmp_path)
    assert cfmu(MO, f"{PKG}.{good}").endswith(".fmu")


def test_record_with_equation_rejected_valid_record_translated(cfmu, tmp_path):
    """A record with an equation section breaks 4.7; a valid record is translated in a model
    (section 12.6 and test_s12_records.py), and is not itself a class to export."""
    assert_rejected("RejectedRecords.mo", "RejectedRecords", "WithEquation",
                    ["record WithEquation", "equation", "MLS 4.7"], tmp_path)
    with pytest.raises(ModelError) as ei:
        export("UnsupportedRecord.mo", "UnsupportedRecord.Point", tmp_path)
    assert "is a record, not a model" in str(ei.value)
    assert cfmu("UnsupportedRecord.mo", "UnsupportedRecord.UsesPoint").endswith(".fmu")
