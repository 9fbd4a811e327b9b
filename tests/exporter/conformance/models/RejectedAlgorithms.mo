package RejectedAlgorithms
  "Statements and functions (MLS chapters 11, 12): each invalid model beside a valid
   neighbour"

  model IfStatementIntegerCondition
    parameter Integer n = 1;
    Real x;
  algorithm
    x := 0;
    if n then //! IfStatementIntegerCondition
      x := time;
    end if;
  end IfStatementIntegerCondition;

  model IfStatementBooleanCondition
    parameter Integer n = 1;
    Real x;
  algorithm
    x := 0;
    if n > 0 then
      x := time;
    end if;
  end IfStatementBooleanCondition;

  model WhileIntegerCondition
    parameter Integer n = 1;
    Real x;
  algorithm
    x := 0;
    while n loop //! WhileIntegerCondition
      x := x + 1;
    end while;
  end WhileIntegerCondition;

  model WhileBooleanCondition
    parameter Integer n = 3;
    Real x;
  algorithm
    x := 0;
    while x < n loop
      x := x + 1;
    end while;
  end WhileBooleanCondition;

  model WhenStatementRealCondition
    Real z(start = 0, fixed = true);
  algorithm
    when time then //! WhenStatementRealCondition
      z := 1;
    end when;
  end WhenStatementRealCondition;

  model WhenStatementBooleanCondition
    Real z(start = 0, fixed = true);
  algorithm
    when time > 0.5 then
      z := 1;
    end when;
  end WhenStatementBooleanCondition;

  model AssignParameter
    parameter Real p = 1;
    Real x;
  algorithm
    p := 2; //! AssignParameter
    x := p * time;
  end AssignParameter;

  model AssignVariable
    parameter Real p = 1;
    Real x;
  algorithm
    x := p * time;
  end AssignVariable;

  model AssignRealToInteger
    Integer i;
  algorithm
    i := 2.5; //! AssignRealToInteger
  end AssignRealToInteger;

  model AssignIntegerToInteger
    Integer i;
  algorithm
    i := 2;
  end AssignIntegerToInteger;

  model AssignContinuousToDiscrete "the example of 3.8"
    Boolean b;
  algorithm
    b := noEvent(time > 0.5); //! AssignContinuousToDiscrete
  end AssignContinuousToDiscrete;

  model AssignDiscreteToDiscrete
    Boolean b;
  algorithm
    b := time > 0.5;
  end AssignDiscreteToDiscrete;

  function withLocal
    input Real a;
    output Real b;
    Real c; //! FunctionPublicLocal
  algorithm
    c := a;
    b := c;
  end withLocal;

  function withProtectedLocal
    input Real a;
    output Real b;
  protected
    Real c;
  algorithm
    c := a;
    b := c;
  end withProtectedLocal;

  model FunctionPublicLocal
    Real x = withLocal(time);
  end FunctionPublicLocal;

  model FunctionProtectedLocal
    Real x = withProtectedLocal(time);
  end FunctionProtectedLocal;

  function assignsInput
    input Real a;
    output Real b;
  algorithm
    a := 2 * a; //! FunctionAssignsInput
    b := a;
  end assignsInput;

  function assignsCopy
    input Real a;
    output Real b;
  protected
    Real a2;
  algorithm
    a2 := 2 * a;
    b := a2;
  end assignsCopy;

  model FunctionAssignsInput
    Real x = assignsInput(time);
  end FunctionAssignsInput;

  model FunctionAssignsLocal
    Real x = assignsCopy(time);
  end FunctionAssignsLocal;

  function derivative
    input Real a;
    output Real b;
  algorithm
    b := der(a); //! FunctionUsesDer
  end derivative;

  function scaled
    input Real a;
    output Real b;
  algorithm
    b := 2 * a;
  end scaled;

  model FunctionUsesDer
    Real x = derivative(time);
  end FunctionUsesDer;

  model FunctionWithoutDer
    Real x = scaled(time);
  end FunctionWithoutDer;

  partial function draft
    input Real a;
    output Real b;
  algorithm
    b := a;
  end draft;

  model PartialFunctionCalled
    Real x = draft(time); //! PartialFunctionCalled
  end PartialFunctionCalled;

  model CompleteFunctionCalled
    Real x = scaled(time);
  end CompleteFunctionCalled;

  function halves
    input Real a;
    output Integer n;
  algorithm
    n := a / 2; //! IntegerOutputAssignedReal
  end halves;

  function counts
    input Real a;
    output Integer n;
  algorithm
    n := if a > 1 then 2 else 1;
  end counts;

  model IntegerOutputAssignedReal
    parameter Real p = 3;
    Real x = halves(p) * time;
  end IntegerOutputAssignedReal;

  model IntegerOutputAssignedInteger
    parameter Real p = 3;
    Real x = counts(p) * time;
  end IntegerOutputAssignedInteger;
end RejectedAlgorithms;
