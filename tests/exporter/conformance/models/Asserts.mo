package Asserts "Section 8.3.7 of the Modelica Language Specification: assert(condition, message,
  level); level error aborts the evaluation, level warning reports and goes on"

  model ErrorInEquation "x = time crosses the limit at t = 0.5: the simulation must fail there"
    Real x = time;
  equation
    assert(x < 0.5, "x exceeded its limit");
    annotation(experiment(StopTime = 1));
  end ErrorInEquation;

  model HoldsEverywhere "the same assert that holds: the simulation runs to the end"
    Real x = time;
  equation
    assert(x < 5, "x exceeded its limit");
    annotation(experiment(StopTime = 1));
  end HoldsEverywhere;

  model Warning "a warning does not stop the simulation"
    Real x(start = 0, fixed = true);
  equation
    der(x) = 1;
    assert(x < 0.5, "x above the accurate range", AssertionLevel.warning);
    annotation(experiment(StopTime = 1));
  end Warning;

  model InAlgorithm "assert as a statement of a model algorithm"
    Real x;
  algorithm
    x := 2*time;
    assert(x < 1, "x too large in the algorithm");
    annotation(experiment(StopTime = 1));
  end InAlgorithm;

  function checkedSqrt "fails outside its domain"
    input Real u;
    output Real y;
  algorithm
    assert(u >= 0, "checkedSqrt of a negative number");
    y := sqrt(u);
  end checkedSqrt;

  model InFunction "the message of an assert inside a function reaches the user"
    Real y;
  equation
    y = checkedSqrt(0.5 - time);
    annotation(experiment(StopTime = 1));
  end InFunction;

  model InWhen "an assert inside a when-clause is checked when the clause fires"
    Integer n(start = 0);
  equation
    when sample(0, 0.1) then
      n = pre(n) + 1;
      assert(n < 4, "too many ticks");
    end when;
    annotation(experiment(StopTime = 1));
  end InWhen;

  model Initial "an assert of an initial equation is checked at initialization"
    parameter Real p = -1;
    Real x(start = p, fixed = true);
  equation
    der(x) = 0;
  initial equation
    assert(p > 0, "p must be positive");
  end Initial;
end Asserts;
