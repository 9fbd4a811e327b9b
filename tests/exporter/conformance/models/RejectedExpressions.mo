package RejectedExpressions
  "Operators, built-ins and variability of expressions (MLS chapter 3): each invalid model
   beside a valid neighbour"

  model BooleanArithmetic
    Real x = true + time; //! BooleanArithmetic
  end BooleanArithmetic;

  model IntegerArithmetic
    Real x = 1 + time;
  end IntegerArithmetic;

  model NotOfReal
    Boolean b = not time; //! NotOfReal
  end NotOfReal;

  model NotOfRelation
    Boolean b = not time > 0.5;
  end NotOfRelation;

  model RealIfExpressionCondition
    Real y = if time then 1 else 2; //! RealIfExpressionCondition
  end RealIfExpressionCondition;

  model BooleanIfExpressionCondition
    Real y = if time > 0.5 then 1 else 2;
  end BooleanIfExpressionCondition;

  model RealEquality
    Boolean b = time == 0.5; //! RealEquality
  end RealEquality;

  model RealOrderedRelation
    Boolean b = time >= 0.5;
  end RealOrderedRelation;

  model BooleanOrder "false < true (3.5): valid"
    Boolean a = time > 0.5;
    Boolean t = true;
    Boolean lt = a < t;
    Boolean ge = a >= t;
  end BooleanOrder;

  function clock
    output Real t;
  algorithm
    t := time; //! TimeInFunction
  end clock;

  model TimeInFunction
    Real x = clock();
  end TimeInFunction;

  function passThrough
    input Real t;
    output Real y;
  algorithm
    y := t;
  end passThrough;

  model TimeAsArgument
    Real x = passThrough(time);
  end TimeAsArgument;

  connector TimedPin
    Real v = time; //! TimeInConnector
    flow Real i;
  end TimedPin;

  model TimeInConnector
    TimedPin p;
  end TimeInConnector;

  connector Pin
    Real v;
    flow Real i;
  end Pin;

  model TimeInModifier
    Pin p(v = time);
  end TimeInModifier;

  model DerOfInteger
    constant Integer n = 1;
    Real a = der(n); //! DerOfInteger
  end DerOfInteger;

  model DerOfReal
    Real x(start = 1, fixed = true);
  equation
    der(x) = -x;
  end DerOfReal;

  model DerOfDiscrete
    discrete Real d(start = 0, fixed = true);
    Real y = der(d); //! DerOfDiscrete
  equation
    when sample(0, 0.1) then
      d = time;
    end when;
  end DerOfDiscrete;

  model DiscreteRead
    discrete Real d(start = 0, fixed = true);
    Real y = d;
  equation
    when sample(0, 0.1) then
      d = time;
    end when;
  end DiscreteRead;

  model SampleStartNotParameter
    Integer i(start = 0, fixed = true);
  equation
    when sample(time, 0.1) then //! SampleStartNotParameter
      i = pre(i) + 1;
    end when;
  end SampleStartNotParameter;

  model SampleStartParameter
    parameter Real t0 = 0.05;
    Integer i(start = 0, fixed = true);
  equation
    when sample(t0, 0.1) then
      i = pre(i) + 1;
    end when;
  end SampleStartParameter;

  model AsinOutOfDomain
    Real r = asin(2) * time; //! AsinOutOfDomain
  end AsinOutOfDomain;

  model AsinInDomain
    Real r = asin(0.5) * time;
  end AsinInDomain;

  model ParameterBoundToTime
    parameter Real p = time; //! ParameterBoundToTime
    Real x = p;
  end ParameterBoundToTime;

  model ParameterBoundToParameter
    parameter Real q = 2;
    parameter Real p = 2 * q;
    Real x = p * time;
  end ParameterBoundToParameter;

  model ConstantBoundToParameter
    parameter Real p = 1;
    constant Real c = p; //! ConstantBoundToParameter
    Real x = c * time;
  end ConstantBoundToParameter;

  model ConstantBoundToConstant
    constant Real c = 2 * 1.5;
    Real x = c * time;
  end ConstantBoundToConstant;

  model BooleanBoundToNoEvent "the example of 3.8"
    Boolean b = noEvent(time > 0.5); //! BooleanBoundToNoEvent
  end BooleanBoundToNoEvent;

  model BooleanBoundToRelation
    Boolean b = time > 0.5;
  end BooleanBoundToRelation;

  model DiscreteValuedEquation
    Boolean b;
  equation
    b = noEvent(time > 0.5); //! DiscreteValuedEquation
  end DiscreteValuedEquation;

  model DiscreteValuedEquationEvent
    Boolean b;
  equation
    b = time > 0.5;
  end DiscreteValuedEquationEvent;

  function round
    input Real x;
    output Integer n;
  algorithm
    n := if x > 0.5 then 1 else 0;
  end round;

  model IntegerOfContinuousFunction
    Real x = time;
    Integer y = round(x); //! IntegerOfContinuousFunction
  end IntegerOfContinuousFunction;

  model IntegerOfDiscreteFunction
    parameter Real p = 0.7;
    Integer y = round(p);
    Real x = y * time;
  end IntegerOfDiscreteFunction;

  model StartNotParameter
    Real x(start = time, fixed = true); //! StartNotParameter
  equation
    der(x) = -x;
  end StartNotParameter;

  model StartParameter
    parameter Real x0 = 2;
    Real x(start = x0, fixed = true);
  equation
    der(x) = -x;
  end StartParameter;
end RejectedExpressions;
