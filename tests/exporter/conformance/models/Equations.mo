package Equations "Conformance models for chapter 8 (equations), except when-equations and events"

  // --------------------------------------------------- 8.3.1 simple equality equations
  model ExpressionOnBothSides "an equation need not have a variable alone on one side"
    Real x;
    Real y;
  equation
    x + y = 2*time;
    x - y = time;
  end ExpressionOnBothSides;

  model OrderIrrelevant "equations are not assignments: their order does not matter"
    Real a;
    Real b;
    Real c;
  equation
    c = a + b;
    b = 2*a;
    a = time;
  end OrderIrrelevant;

  model SolvedForTheRightSide "the unknown of an equation may appear on its right side"
    Real x;
    Real y;
  equation
    time = 2*x - 1;
    3 = y*(1 + time);
  end SolvedForTheRightSide;

  model DifferentialEquation
    Real x(start = 1, fixed = true);
    Real v(start = 0, fixed = true);
  equation
    der(x) = v;
    der(v) + x = 0;
  end DifferentialEquation;

  model ImplicitDerivative "der() inside an expression: 2*der(x) + x = sin(time)"
    Real x(start = 0, fixed = true);
  equation
    2*der(x) + x = sin(time);
  end ImplicitDerivative;

  model DeclarationEquation "Real y = e is the equation y = e"
    Real x(start = 2, fixed = true);
    Real y = 3*x;
  equation
    der(x) = -x;
  end DeclarationEquation;

  model LinearSystem "simultaneous equations solved together"
    Real x;
    Real y;
    Real z;
  equation
    x + 2*y - z = time;
    2*x - y + z = 1;
    x + y + z = 2*time;
  end LinearSystem;

  model NonlinearEquation "an implicit nonlinear equation"
    Real x(start = 1);
  equation
    x^3 + x = 2 + time;
  end NonlinearEquation;

  // ----------------------------------------------------------- 8.3.2 for-equations
  model ForRanges
    parameter Integer n = 3;
    Real a[3];
    Real b[3];
    Real c[4];
    Real d[n];
  equation
    for i in 1:3 loop
      a[i] = i*time;
    end for;
    for i in {3, 1, 2} loop
      b[i] = i + time;
    end for;
    for i in 1:2:7 loop
      c[div(i + 1, 2)] = i*time;
    end for;
    for i in 1:n loop
      d[i] = (n + 1 - i)*time;
    end for;
    for i in 1:0 loop
      a[i] = 0; // empty range: no equation
    end for;
  end ForRanges;

  model NestedFor
    Real M[2, 3];
    Real N[2, 3];
  equation
    for i in 1:2 loop
      for j in 1:3 loop
        M[i, j] = i*10 + j + time;
      end for;
    end for;
    for i in 1:2, j in 1:3 loop
      N[i, j] = i*j*time;
    end for;
  end NestedFor;

  model ForOverExpression "the range of a for-equation may be any vector expression"
    Real x[3];
  equation
    for v in {2.5, -1, 4} loop
      x[if v > 3 then 3 else if v > 0 then 1 else 2] = v*time;
    end for;
  end ForOverExpression;

  // ------------------------------------------------------------ 8.3.4 if-equations
  model IfParameterCondition "a parameter condition selects a branch at export"
    parameter Boolean useA = false;
    parameter Integer mode = 2;
    Real y;
    Real z;
  equation
    if useA then
      y = 1;
    else
      y = 2*time;
    end if;
    if mode == 1 then
      z = -1;
    elseif mode == 2 then
      z = 3*time;
    else
      z = 0;
    end if;
  end IfParameterCondition;

  model IfDifferentCounts "branches with different numbers of equations, parameter condition"
    parameter Boolean twoEquations = true;
    Real x;
    Real y;
  equation
    if twoEquations then
      x = time;
      y = 2*time;
    else
      x = 1;
    end if;
    if not twoEquations then
      y = 0;
    end if;
  end IfDifferentCounts;

  model IfTimeCondition "a time-varying condition: conditional equations"
    Real y;
    Real z;
  equation
    if time < 0.5 then
      y = 1;
    elseif time < 0.75 then
      y = 2*time;
    else
      y = -time;
    end if;
    if time >= 0.25 then
      z = y + 1;
    else
      z = 0;
    end if;
  end IfTimeCondition;

  model IfTimeDifferentCounts "time-varying condition with branches of different sizes"
    Real x;
    Real y;
  equation
    y = 1;
    if time < 0.5 then // different counts
      x = time;
    else
    end if;
  end IfTimeDifferentCounts;

  model IfImplicitBranches "if-equation whose branches are implicit equations"
    Real x;
  equation
    if time < 0.5 then
      2*x = time;
    else
      x + time = 1;
    end if;
  end IfImplicitBranches;

  // ------------------------------------------------- 8.4 synchronous data-flow, balance
  model TooManyEquations
    Real x;
  equation
    x = time;
    x = 2*time; // surplus
  end TooManyEquations;

  model TooFewEquations
    Real x;
    Real y; // undetermined
  equation
    x + y = time;
  end TooFewEquations;

end Equations;
