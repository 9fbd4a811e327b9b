package IfEquations "Conformance models for 8.3.4 (if-equations)"

  model ParameterCondition
    parameter Boolean b = true;
    Real x;
  equation
    if b then
      x = 1 + time;
    else
      x = 2;
    end if;
  end ParameterCondition;

  model ParameterSizes "branches of different sizes under an evaluable condition"
    parameter Integer n = 2;
    Real x;
    Real y;
  equation
    if n > 1 then
      x = 1;
      y = 2*time;
    else
      x = 3;
    end if;
    if n <= 1 then
      y = 5;
    end if;
  end ParameterSizes;

  model NotParameter
    parameter Boolean b = not true;
    Boolean c = b or false;
    Real x;
  equation
    if c then
      x = 0;
    else
      x = time;
    end if;
  end NotParameter;

  model VariableCondition "equal branches under a condition that changes: conditional"
    Real x;
    Real y;
  equation
    if time > 0.5 then
      x = 1;
      y = time;
    else
      x = 2;
      y = -time;
    end if;
  end VariableCondition;

  model MixedConditions "an evaluable condition first, then one that changes"
    parameter Boolean off = false;
    Real x;
  equation
    if off then
      x = 0;
    elseif time > 0.5 then
      x = 1;
    else
      x = 2;
    end if;
  end MixedConditions;

  model VariableSizes
    Real x;
    Real y;
  equation
    y = time;
    if time > 0.5 then // sizes differ
      x = 1;
    end if;
  end VariableSizes;

  model FixedFalseCondition "a parameter computed at initialization is not evaluable"
    parameter Real p(fixed = false, start = 0);
    Real x;
  initial equation
    p = 2;
  equation
    if p > 1 then
      x = 1;
    else
      x = 2;
    end if;
  end FixedFalseCondition;

  function neverCalled
    output Boolean b;
  algorithm
    assert(false, "a condition after the one that holds was evaluated");
    b := true;
  end neverCalled;

  model EvaluationOrder "the conditions are evaluated in order until one holds"
    parameter Integer i = 4;
    Real x;
  equation
    if i == 4 then
      x = 3*time;
    elseif neverCalled() then
      x = 4;
    end if;
  end EvaluationOrder;
end IfEquations;
