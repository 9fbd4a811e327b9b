"""Specification section 13.2 (import-clauses) with the lookup of 5.3.1: ``import A.B.C``,
``import D = A.B.C``, ``import A.B.*`` and ``import A.B.{C, D}`` make the public classes and
constants of a package available by a short name; the name in the clause is fully qualified;
elements of the class itself come first, then qualified imports, then unqualified ones; the
clauses are not inherited; one imports only from packages, only public definitions, one
definition per name. References: the constants of the model written by hand."""
import pytest

from conformance_helpers import BOTH, assert_refused, at, simulate
from pyharness.exporter.errors import ModelError

MO = "ImportClauses.mo"
T = [0.0, 0.5, 1.0]


def run(cfmu, cls, names, fmi_type):
    return simulate(cfmu(MO, f"ImportClauses.{cls}"), names, stop=1.0, dt=0.5,
                    fmi_type=fmi_type)


@pytest.mark.parametrize("cls, side, const", [
    ("Qualified", 3.0, 9.81),       # Square(a = 3), g of Units
    ("Renaming", 2.0, 3.0),         # S.Square, S.k
    ("Unqualified", 2.0, 3.0),      # Square, k of Units.Shapes
    ("Multiple", 4.0, 3.0),         # Square(a = 4), k
])
@BOTH
def test_imported_class_and_constant(cfmu, fmi_type, cls, side, const):
    other = "w" if cls == "Qualified" else "y"
    r = run(cfmu, cls, ["s.area", other], fmi_type)
    for t in T:
        assert at(r, t, "s.area") == pytest.approx(side ** 2 * t, abs=1e-12)
        assert at(r, t, other) == pytest.approx(const * t, abs=1e-12)


@pytest.mark.parametrize("cls, const", [("LocalFirst", 2.0), ("QualifiedFirst", 1.62)])
@BOTH
def test_lookup_order(cfmu, fmi_type, cls, const):
    r = run(cfmu, cls, ["y"], fmi_type)
    for t in T:
        assert at(r, t, "y") == pytest.approx(const * t, abs=1e-12)


@pytest.mark.parametrize("cls, marker, what", [
    ("NotInherited", "Real z = g*time;", "unknown name 'g'"),
    ("FromModel", "import ImportClauses.Qualified.w;", "only be imported from packages"),
    ("Ambiguous", "import ImportClauses.Other.*;", "(MLS 5.3.1 Simple Name Lookup"),
    ("SameName", "import g = ImportClauses.Other.g;", "(MLS 13.2.2 Rules for Import-Clauses)"),
    ("ProtectedImport", "import ImportClauses.WithProtected.b;", "protected element"),
])
def test_invalid_import_is_rejected(tmp_path, cls, marker, what):
    assert_refused(tmp_path, MO, f"ImportClauses.{cls}", marker, ModelError, what)
