"""Specification chapter 7 (inheritance, modification): the kinds of base class each kind of
class may extend (7.1.3), inherited elements of one name are identical (7.1), two arguments
of one modification never modify the same element or attribute (7.2.4) and a final element
is not modified (7.2.6). Each invalid model is refused with file:line and the rule; its
valid neighbour is built."""
from rejected_helpers import assert_rejected, cases

MO, PKG = "RejectedInheritance.mo", "RejectedInheritance"


@cases(
    ("BlockExtendsModel", "BlockExtendsBlock", ["block FromModel", "model", "MLS 7.1.3"]),
    ("ConnectorExtendsModel", "ConnectorExtendsConnector",
     ["connector ModelPin", "model", "MLS 7.1.3"]),
    ("FunctionExtendsModel", "FunctionWithoutExtends", ["function double", "model",
                                                        "MLS 7.1.3"]),
    ("ModelExtendsPackage", "ModelExtendsModel", ["model ModelExtendsPackage", "package",
                                                  "MLS 7.1.3"]),
    ("DuplicateModification", "SingleModification", ["'x'", "twice", "MLS 7.2.4"]),
    ("DuplicateAttribute", "DifferentAttributes", ["'start'", "twice", "MLS 7.2.4"]),
    ("DuplicateNested", "NestedDifferentElements", ["'b.c'", "twice", "MLS 7.2.4"]),
    ("DuplicateInShortClass", "SingleInShortClass", ["'x'", "twice", "MLS 7.2.4"]),
    ("FinalModified", "FinalKept", ["final", "MLS 7.2.6"]),
    ("InheritedClassDiffers", "InheritedClassIdentical", ["class Part", "identical",
                                                          "MLS 7.1"]),
)
def test_inheritance_rule_rejected_and_neighbour_built(cfmu, tmp_path, bad, good, words):
    assert_rejected(MO, PKG, bad, words, tmp_path)
    assert cfmu(MO, f"{PKG}.{good}").endswith(".fmu")
