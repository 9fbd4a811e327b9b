package MultipleOutputs "Conformance models for 12.4.3 (functions with several outputs) and 8.3.1"

  function three
    input Real u;
    output Real o1;
    output Real o2;
    output Real o3;
  algorithm
    o1 := u;
    o2 := 2*u;
    o3 := 3*u;
  end three;

  model OmittedInEquations
    Real a, c, d, e, g;
  equation
    (a, , c) = three(time);
    (d, e, ) = three(1 + time);
    (, g) = three(2*time);
  end OmittedInEquations;

  model OmittedInStatements "the example of 11.2.1.1: (, x[2], x[1]) := f(3, 4)"
    Real p, q;
    Real x[2];
  algorithm
    (p, , q) := three(time);
    (, x[2], x[1]) := three(1 + time);
  end OmittedInStatements;

  model TooManyResults
    Real a, b, c, d;
  equation
    (a, b, c, d) = three(time); // four results
  end TooManyResults;

  model NotAReference
    Real a, b;
  equation
    (a, 2*b) = three(time); // an expression
  end NotAReference;
end MultipleOutputs;
