package Conditional "Conformance models for section 4.4.5 (conditional components)"
  connector Pin "an electrical pin"
    Real v "potential";
    flow Real i "current into the component";
  end Pin;

  model Source "a voltage ramp to ground"
    parameter Real V = 1 "slope";
    Pin p;
  equation
    p.v = V*time;
  end Source;

  model Load "a resistor to ground"
    parameter Real R = 2 "resistance";
    Pin p;
  equation
    p.v = R*p.i;
  end Load;

  model Circuit "a second load only when 'second': removed with its connection otherwise"
    parameter Boolean second = false "whether l2 exists";
    Source s;
    Load l1(R = 2);
    Load l2(R = 4) if second;
  equation
    connect(s.p, l1.p);
    connect(s.p, l2.p);
    annotation(experiment(StopTime = 1));
  end Circuit;

  model CircuitWithSecond = Circuit(second = true) "both loads";

  model Variables "variables that exist only when their condition holds"
    parameter Boolean on = true;
    Real x = 2*time if on;
    Real y = 3*time if not on;
    annotation(experiment(StopTime = 1));
  end Variables;

  model ModifiedRemoved "a modifier of a removed component has no effect"
    Variables v(on = false, x = 5*time);
    annotation(experiment(StopTime = 1));
  end ModifiedRemoved;

  // ----------------------------------------------------------- to be rejected
  model UsedInEquation "a conditional component is only modified or connected"
    parameter Boolean on = true;
    Real x if on;
  equation
    x = time;
  end UsedInEquation;

  model TimeVaryingCondition "the condition is a parameter expression"
    Boolean b = time > 0.5;
    Real x = 1 if b;
  end TimeVaryingCondition;

  model IntegerCondition "the condition is Boolean"
    parameter Integer n = 1;
    Real x = 1 if n;
  end IntegerCondition;
end Conditional;
