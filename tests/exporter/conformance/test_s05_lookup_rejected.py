"""Specification 5.3 (static name lookup): simple lookup stops at an encapsulated class and
finds components before classes (5.3.1); a composite name A.B looks inside a package (or at
an encapsulated element) and never inside a partial class (5.3.2). Each invalid model is
refused with file:line and the rule; its valid neighbour is built."""
from rejected_helpers import assert_rejected, cases

MO, PKG = "RejectedLookup.mo", "RejectedLookup"


@cases(
    ("LookupOutsideEncapsulated", "LookupThroughEnclosingClass",
     ["'k'", "encapsulated", "MLS 5.3.1"]),
    ("LookupInsideModel", "LookupInsidePackage", ["Holder.Inner", "not a package",
                                                  "MLS 5.3.2"]),
    ("LookupInsidePartial", "LookupInsideComplete", ["Draft.c", "partial", "MLS 5.3.2"]),
    ("ComponentHidesClass", "ComponentBesideClass", ["component 'Gain'", "hides",
                                                     "MLS 5.3.1"]),
)
def test_lookup_rule_rejected_and_neighbour_built(cfmu, tmp_path, bad, good, words):
    assert_rejected(MO, PKG, bad, words, tmp_path)
    assert cfmu(MO, f"{PKG}.{good}").endswith(".fmu")
