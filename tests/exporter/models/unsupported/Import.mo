package Import
  package Consts
    constant Real c = 2;
  end Consts;
  model UsesImport
    import Import.Consts.c;
    Real x(start = 1, fixed = true);
  equation
    der(x) = -c*x;
  end UsesImport;
end Import;
