package Initialization "Conformance models for section 8.6 (initialization)"

  model FixedStart "fixed = true: the start value is the initial value"
    Real x(start = 2, fixed = true);
  equation
    der(x) = -x;
  end FixedStart;

  model StartExpression "a start value given by an expression of parameters"
    parameter Real p = 1.5;
    Real x(start = 2*p, fixed = true);
  equation
    der(x) = -x;
  end StartExpression;

  model InitialEquation "initial equation x = 3"
    Real x;
  initial equation
    x = 3;
  equation
    der(x) = -2*x;
  end InitialEquation;

  model SteadyState "initial equation der(x) = 0: start in equilibrium"
    parameter Real a = 4;
    Real x(start = 0);
  initial equation
    der(x) = 0;
  equation
    der(x) = a - x + time;
  end SteadyState;

  model SecondOrder "two states, one fixed by its start, one by an initial equation"
    Real x(start = 1, fixed = true);
    Real v;
  initial equation
    v = 0.5;
  equation
    der(x) = v;
    der(v) = -x;
  end SecondOrder;

  model InitialEquationOnAlgebraic "an initial equation on an algebraic variable"
    Real x;
    Real y;
  initial equation
    y = 3;
  equation
    y = x + 1;
    der(x) = -x;
  end InitialEquationOnAlgebraic;

  model ImplicitInitialSystem "initial equations solved together"
    Real x;
    Real y;
  initial equation
    x + y = 3;
    x - y = 1;
  equation
    der(x) = -x;
    der(y) = -y;
  end ImplicitInitialSystem;

  model FreeParameter "parameter Real k(fixed = false) computed by an initial equation"
    parameter Real k(fixed = false, start = 1);
    Real x(start = 1, fixed = true);
  initial equation
    der(x) = -3;
  equation
    der(x) = -k*x;
  end FreeParameter;

  model FreeParameterFromParameter "fixed = false parameter from other parameters"
    parameter Real a = 2;
    parameter Real b(fixed = false);
    Real y = b*time;
  initial equation
    b = a^2 + 1;
  end FreeParameterFromParameter;

  model CalculatedParameters "parameters bound to expressions of others (8.6: computed first)"
    parameter Real a = 2;
    parameter Real b = 3*a;
    parameter Real c = b + a;
    Real x(start = 0, fixed = true);
  equation
    der(x) = c;
  end CalculatedParameters;

  model DefaultStartOfState "no fixed, no initial equation: a state starts at its start"
    Real x(start = 5);
  equation
    der(x) = 1;
  end DefaultStartOfState;

  model OverDetermined "fixed = true and an initial equation for the same state"
    Real x(start = 1, fixed = true);
  initial equation
    x = 2; // too many
  equation
    der(x) = -x;
  end OverDetermined;

  model InitialAlgorithm
    Real x;
  initial algorithm
    x := 2; // initial algorithm
  equation
    der(x) = -x;
  end InitialAlgorithm;

  model InitialCall "initial() is true during initialization only"
    Real x(start = 0, fixed = true);
    Real w;
    Real y;
  initial equation
    w = if initial() then 7 else -1;
  equation
    der(x) = 1;
    der(w) = 0;
    y = if initial() then 7 else x;
  end InitialCall;

  model BoundToFreeParameter "parameters bound to a fixed = false parameter, directly, through
    another binding and through a component modifier: computed during initialization"
    model Gain
      parameter Real k = 1;
      input Real u;
      output Real y = k*u;
    end Gain;
    parameter Real p(fixed = false, start = 1);
    parameter Real q = 2*p;
    parameter Real r = q + 1;
    Gain g(k = p, u = 1);
    Real x(start = 1, fixed = true);
    Real z;
  initial equation
    p = 3;
  equation
    der(x) = -q*x;
    z = r*time;
  end BoundToFreeParameter;

  model FreeParameterThroughBinding "an initial equation reads a parameter bound to a
    fixed = false parameter that another initial equation determines"
    parameter Real a(fixed = false, start = 1);
    parameter Real b = a + 1;
    Real x;
  initial equation
    a = 2;
    x = b;
  equation
    der(x) = -x;
  end FreeParameterThroughBinding;

  model FreeParameterSizesArray "an array size from a parameter computed at initialization"
    parameter Real p(fixed = false, start = 1);
    parameter Integer n = integer(p);
    Real x[n](each start = 1, each fixed = true);
  initial equation
    p = 2;
  equation
    der(x) = -x;
  end FreeParameterSizesArray;

end Initialization;
