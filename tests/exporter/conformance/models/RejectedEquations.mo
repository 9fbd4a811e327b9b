package RejectedEquations
  "Equations (MLS chapter 8): each invalid model beside a valid neighbour"

  model IfEquationRealCondition
    Real x = time;
    Real y;
  equation
    if x then //! IfEquationRealCondition
      y = 1;
    else
      y = 2;
    end if;
  end IfEquationRealCondition;

  model IfEquationBooleanCondition
    Real x = time;
    Real y;
  equation
    if x > 0.5 then
      y = 1;
    else
      y = 2;
    end if;
  end IfEquationBooleanCondition;

  model IfEquationIntegerParameter
    parameter Integer n = 1;
    Real y;
  equation
    if n then //! IfEquationIntegerParameter
      y = 1;
    else
      y = 2;
    end if;
  end IfEquationIntegerParameter;

  model IfEquationIntegerRelation
    parameter Integer n = 1;
    Real y;
  equation
    if n > 0 then
      y = 1;
    else
      y = 2;
    end if;
  end IfEquationIntegerRelation;

  model WhenIntegerCondition
    Integer i = if time > 0.5 then 1 else 0;
    Real z(start = 0, fixed = true);
  equation
    when i then //! WhenIntegerCondition
      z = time;
    end when;
  end WhenIntegerCondition;

  model WhenBooleanCondition
    Integer i = if time > 0.5 then 1 else 0;
    Real z(start = 0, fixed = true);
  equation
    when i > 0 then
      z = time;
    end when;
  end WhenBooleanCondition;

  model Fall
    Real h(start = 1, fixed = true);
    Real v(start = 0, fixed = true);
    parameter Real e = 0.5;
  equation
    der(h) = v;
    der(v) = -9.81;
  end Fall;

  model ReinitParameter
    extends Fall;
  equation
    when h < 0 then
      reinit(e, 0.4); //! ReinitParameter
    end when;
  end ReinitParameter;

  model ReinitState
    extends Fall;
  equation
    when h < 0 then
      reinit(v, -e * pre(v));
    end when;
  end ReinitState;

  model ReinitNonState
    Real x;
  equation
    x = time;
    when time > 0.5 then
      reinit(x, 1); //! ReinitNonState
    end when;
  end ReinitNonState;

  model ReinitDifferentiated
    Real x(start = 0, fixed = true);
  equation
    der(x) = 1;
    when time > 0.5 then
      reinit(x, 0);
    end when;
  end ReinitDifferentiated;

  model ReinitOutsideWhen
    Real x(start = 0, fixed = true);
  equation
    der(x) = 1;
    reinit(x, 0); //! ReinitOutsideWhen
  end ReinitOutsideWhen;

  model AssertIntegerCondition
    Real x = time;
  equation
    assert(1, "not a Boolean"); //! AssertIntegerCondition
  end AssertIntegerCondition;

  model AssertBooleanCondition
    Real x = time;
  equation
    assert(x < 10, "x stays below 10");
  end AssertBooleanCondition;

  model AssertNonStringMessage
    Real x = time;
  equation
    assert(x < 10, 1); //! AssertNonStringMessage
  end AssertNonStringMessage;
end RejectedEquations;
