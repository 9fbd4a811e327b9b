package RejectedTypes
  "Type compatibility (MLS 6.7, 10.6.13 standard type coercion, 4.4.2.1): each invalid model
   beside a valid neighbour"

  model IntegerBoundToReal
    Integer i = 1.5; //! IntegerBoundToReal
    Real x = i + time;
  end IntegerBoundToReal;

  model IntegerBoundToInteger
    Integer i = 2;
    Real x = i + time "Integer is coerced to Real";
  end IntegerBoundToInteger;

  model IntegerParameterBoundToReal
    parameter Real p = 2.5;
    parameter Integer n = p; //! IntegerParameterBoundToReal
    Real x = n * time;
  end IntegerParameterBoundToReal;

  model RealParameterBoundToInteger
    parameter Integer n = 2;
    parameter Real p = n;
    Real x = p * time;
  end RealParameterBoundToInteger;

  model IntegerEquationReal
    Integer i;
  equation
    i = time; //! IntegerEquationReal
  end IntegerEquationReal;

  model IntegerEquationDiscrete
    Integer i;
  equation
    i = if time > 0.5 then 1 else 0;
  end IntegerEquationDiscrete;

  model IntegerWhenReal
    Integer i(start = 0, fixed = true);
  equation
    when sample(0, 0.1) then
      i = time * 10; //! IntegerWhenReal
    end when;
  end IntegerWhenReal;

  model IntegerWhenInteger
    Integer i(start = 0, fixed = true);
  equation
    when sample(0, 0.1) then
      i = pre(i) + 1;
    end when;
  end IntegerWhenInteger;

  model BooleanEquationReal
    Boolean b;
  equation
    b = time; //! BooleanEquationReal
  end BooleanEquationReal;

  model BooleanEquationRelation
    Boolean b;
  equation
    b = time > 0.5;
  end BooleanEquationRelation;

  model RealBoundToBoolean
    Real x = true; //! RealBoundToBoolean
  end RealBoundToBoolean;

  model RealBoundToIfExpression
    Real x = if time > 0.5 then 1 else 0;
  end RealBoundToIfExpression;

  model IntegerStartReal
    Integer i(start = 0.5, fixed = true); //! IntegerStartReal
  equation
    when sample(0, 0.1) then
      i = pre(i) + 1;
    end when;
  end IntegerStartReal;

  model IntegerStartInteger
    Integer i(start = 1, fixed = true);
  equation
    when sample(0, 0.1) then
      i = pre(i) + 1;
    end when;
  end IntegerStartInteger;

  function twice
    input Integer n;
    output Real y;
  algorithm
    y := 2 * n;
  end twice;

  model IntegerInputGivenReal
    Real x = twice(1.5) * time; //! IntegerInputGivenReal
  end IntegerInputGivenReal;

  model IntegerInputGivenInteger
    Real x = twice(3) * time;
  end IntegerInputGivenInteger;

  model IfBranchesIncompatible
    Real x = if time > 0.5 then 1 else false; //! IfBranchesIncompatible
  end IfBranchesIncompatible;

  model IfBranchesNumeric
    Real x = if time > 0.5 then 1 else 2.5;
  end IfBranchesNumeric;

  model ArrayElementsIncompatible
    Real x[2] = {time, true}; //! ArrayElementsIncompatible
  end ArrayElementsIncompatible;

  model ArrayElementsNumeric
    Real x[2] = {time, 1};
  end ArrayElementsNumeric;
end RejectedTypes;
