package ImportClauses "Conformance models for section 13.2 (import-clauses)"
  package Units "the package definitions are imported from"
    constant Real g = 9.81 "a package constant";
    package Shapes
      constant Real k = 3 "a constant of a nested package";
      model Square
        parameter Real a = 2 "side";
        Real area = a^2*time "area, growing with time";
      end Square;
    end Shapes;
  end Units;

  package Other
    constant Real g = 1.62 "another constant named g";
  end Other;

  package WithProtected
    constant Real a = 1;
  protected
    constant Real b = 2;
  end WithProtected;

  model Qualified "import A.B.C: C stands for A.B.C"
    import ImportClauses.Units.Shapes.Square;
    import ImportClauses.Units.g;
    Square s(a = 3);
    Real w = g*time;
    annotation(experiment(StopTime = 1));
  end Qualified;

  model Renaming "import D = A.B: D stands for A.B"
    import S = ImportClauses.Units.Shapes;
    S.Square s;
    Real y = S.k*time;
    annotation(experiment(StopTime = 1));
  end Renaming;

  model Unqualified "import A.B.*: every public definition of A.B"
    import ImportClauses.Units.Shapes.*;
    Square s;
    Real y = k*time;
    annotation(experiment(StopTime = 1));
  end Unqualified;

  model Multiple "import A.B.{C, D}"
    import ImportClauses.Units.Shapes.{Square, k};
    Square s(a = 4);
    Real y = k*time;
    annotation(experiment(StopTime = 1));
  end Multiple;

  model LocalFirst "a local element comes before an import (5.3.1)"
    import ImportClauses.Units.g;
    constant Real g = 2;
    Real y = g*time;
    annotation(experiment(StopTime = 1));
  end LocalFirst;

  model QualifiedFirst "a qualified import comes before an unqualified one (5.3.1)"
    import ImportClauses.Units.*;
    import ImportClauses.Other.g;
    Real y = g*time;
    annotation(experiment(StopTime = 1));
  end QualifiedFirst;

  // ----------------------------------------------------------- to be rejected
  model Base
    import ImportClauses.Units.g;
    Real y = g*time;
  end Base;

  model NotInherited "import-clauses are not inherited (13.2.2)"
    extends Base;
    Real z = g*time;
  end NotInherited;

  model FromModel "definitions are imported from packages only (13.2.1)"
    import ImportClauses.Qualified.w;
    Real y = time;
  end FromModel;

  model Ambiguous "a name found through two unqualified imports"
    import ImportClauses.Units.*;
    import ImportClauses.Other.*;
    Real y = g*time;
  end Ambiguous;

  model SameName "two qualified imports of one name (13.2.2)"
    import ImportClauses.Units.g;
    import g = ImportClauses.Other.g;
    Real y = time;
  end SameName;

  model ProtectedImport "only public definitions are imported (13.2)"
    import ImportClauses.WithProtected.b;
    Real y = b*time;
  end ProtectedImport;
end ImportClauses;
