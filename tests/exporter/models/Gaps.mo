package Gaps "minimal models of exporter bugs, now fixed (see test_exporter_regressions.py)"
  model Decay
    Real x(start = 2, fixed = true);
  equation
    der(x) = -x;
  end Decay;
  model OutputAlias "top-level alias of a component's state"
    Decay d;
    output Real y = d.x;
  end OutputAlias;
  model IfOnState "if-expression on a state: a state event"
    Real x(start = 0, fixed = true);
    Real sgn;
  equation
    der(x) = 1;
    sgn = if x > 0.6 then 1 else -1;
  end IfOnState;
  model AlgorithmIfOnState "if statement on a state in an algorithm"
    Real x(start = 0, fixed = true);
    Real sgn;
  equation
    der(x) = 1;
  algorithm
    if x > 0.6 then
      sgn := 1;
    else
      sgn := -1;
    end if;
  end AlgorithmIfOnState;
  model IntegerFromRelation "Integer variable set from a relation"
    Real x(start = 0, fixed = true);
    Integer n;
  equation
    der(x) = 1;
    n = if time > 0.5 then 1 else 0;
  end IntegerFromRelation;
  model IntegerInAlgorithm "Integer counter in a model algorithm"
    Real x(start = 0, fixed = true);
    Integer nPos;
  equation
    der(x) = 1;
  algorithm
    nPos := 0;
    for k in 1:3 loop
      if k*time > 1 then
        nPos := nPos + 1;
      end if;
    end for;
  end IntegerInAlgorithm;
  model EachStart "each start on an array"
    Real x[3](each start = 1, each fixed = true);
  equation
    der(x) = -x;
  end EachStart;
  model InitialEquationState "x set by an initial equation, not by its start"
    parameter Real p = 1.5;
    Real x;
  initial equation
    x = 2*p;
  equation
    der(x) = -x;
  end InitialEquationState;
  model FreeParameter "parameter fixed=false from an initial equation"
    parameter Real p(fixed = false);
    Real x(start = 2, fixed = true);
  initial equation
    p = 3*x;
  equation
    der(x) = -p*x;
  end FreeParameter;
end Gaps;
