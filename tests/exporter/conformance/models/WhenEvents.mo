package WhenEvents "Section 8.3.5 and 8.5 of the Modelica Language Specification: the equations
  of when-clauses are active at their event instants and are solved together with the rest of
  the model; a variable assigned in a when-clause is read with its new value at that instant,
  pre(v) is the value before the event"

  model PIInOrder "two equations of one clause, the second reads the first"
    parameter Real Ts = 0.1, kp = 2, ki = 0.5;
    Real e = 1 - 0.5*time "error signal";
    discrete Real integ(start = 0), u(start = 0);
  equation
    when sample(0, Ts) then
      integ = pre(integ) + Ts*e;
      u = kp*e + ki*integ;
    end when;
    annotation(experiment(StopTime = 1));
  end PIInOrder;

  model PIReversed "the same clause with its equations in the other order"
    parameter Real Ts = 0.1, kp = 2, ki = 0.5;
    Real e = 1 - 0.5*time "error signal";
    discrete Real integ(start = 0), u(start = 0);
  equation
    when sample(0, Ts) then
      u = kp*e + ki*integ;
      integ = pre(integ) + Ts*e;
    end when;
    annotation(experiment(StopTime = 1));
  end PIReversed;

  model TwoClocks "the slow clause reads what the fast clause assigns at their shared tick"
    parameter Real T = 0.2;
    Integer slow(start = -1), slowFirst(start = -1);
    Integer fast(start = 0);
  equation
    when sample(0, T) then
      slowFirst = fast "written before the fast clause in the source";
    end when;
    when sample(0, T/2) then
      fast = pre(fast) + 1;
    end when;
    when sample(0, T) then
      slow = fast;
    end when;
    annotation(experiment(StopTime = 1));
  end TwoClocks;

  model ThroughContinuous "a continuous equation reads a discrete variable assigned at the tick;
    another clause at the same tick reads the continuous variable"
    discrete Real b(start = 0);
    Integer a(start = 0);
    Real c;
  equation
    when sample(0, 0.1) then
      b = c + 0.5;
    end when;
    c = 2*a;
    when sample(0, 0.1) then
      a = pre(a) + 1;
    end when;
    annotation(experiment(StopTime = 1));
  end ThroughContinuous;

  model RelationChain "a clause triggered by a relation; its equations chain in reverse order"
    parameter Real f = 1;
    constant Real pi = 3.141592653589793;
    discrete Real t2(start = 0), t1(start = 0);
    Integer m(start = 0), n(start = 0);
  equation
    when sin(2*pi*f*time) > 0.5 then
      m = 10*n;
      t2 = t1 + 1;
      n = pre(n) + 1;
      t1 = time;
    end when;
    annotation(experiment(StopTime = 2.5));
  end RelationChain;

  model FIR "a discrete FIR filter written as a delay chain inside one clause"
    parameter Real Ts = 0.1, a = 0.5, b = 0.3, c = 0.2;
    Real u = sin(3*time) + time;
    discrete Real d1(start = 0), d2(start = 0), d3(start = 0), y(start = 0);
  equation
    when sample(0, Ts) then
      y = a*d1 + b*d2 + c*d3;
      d3 = pre(d2);
      d2 = pre(d1);
      d1 = u;
    end when;
    annotation(experiment(StopTime = 1));
  end FIR;

  model ElseWhen "the first active branch of when/elsewhen has priority"
    Integer k(start = 0);
    Boolean close(start = false);
  equation
    when sample(0, 0.1) then
      k = pre(k) + 1;
    end when;
    when k >= 3 and k < 100 and mod(k, 3) == 0 then
      close = true;
    elsewhen k >= 5 then
      close = false;
    end when;
    annotation(experiment(StopTime = 1));
  end ElseWhen;

  model VectorCondition "a when-clause with a vector of conditions fires when any becomes true;
    initial() in the vector makes it active during initialization"
    Real x(start = 1, fixed = true);
    discrete Real held(start = -1);
    Integer fired(start = 0);
  equation
    der(x) = -x;
    when {initial(), time >= 0.25, time >= 0.5} then
      held = x;
      fired = pre(fired) + 1;
    end when;
    annotation(experiment(StopTime = 1));
  end VectorCondition;

  model InitialClause "when initial(): active only during initialization"
    parameter Real p = 3;
    discrete Real atStart(start = 0);
    Real y;
  equation
    when initial() then
      atStart = 2*p;
    end when;
    y = atStart + time;
    annotation(experiment(StopTime = 1));
  end InitialClause;

  model Hysteresis "Modelica.Blocks.Logical.Hysteresis's equation: a Boolean equation reading its
    own pre, outside any when-clause"
    parameter Real hi = 0.5, lo = -0.2;
    constant Real pi = 3.141592653589793;
    Real u = sin(2*pi*time);
    Boolean y(start = false);
    Integer rises(start = 0);
  equation
    y = not pre(y) and u > hi or pre(y) and u > lo;
    when y then
      rises = pre(rises) + 1;
    end when;
    annotation(experiment(StopTime = 2));
  end Hysteresis;

  model IntegerPre "an Integer defined by an if-expression that reads its own pre; edge and
    change in conditions"
    constant Real pi = 3.141592653589793;
    Real u = sin(2*pi*time);
    Boolean high = u > 0.5;
    Integer count(start = 0);
    Integer changes(start = 0);
  equation
    count = if edge(high) then pre(count) + 1 else pre(count);
    when change(high) then
      changes = pre(changes) + 1;
    end when;
    annotation(experiment(StopTime = 2));
  end IntegerPre;

  model SingleAssignment "two when-equations defining one variable (section 8.3.5.3): must be refused"
    Boolean close(start = false);
  equation
    when time > 0.5 then
      close = true;
    end when;
    when time > 0.7 then
      close = false;
    end when;
  end SingleAssignment;

  model WhenAlgorithmOrder "when-statements of one algorithm run in order; variables they assign
    start from pre (section 11.1.2)"
    Integer n(start = 0), twice(start = 0);
  algorithm
    when sample(0, 0.1) then
      n := pre(n) + 1;
      twice := 2*n;
    end when;
    annotation(experiment(StopTime = 1));
  end WhenAlgorithmOrder;
  model ElseWhenStatements "elsewhen in a when-statement, vector conditions in both branches"
    discrete Real level(start = 0);
    Real area(start = 0, fixed = true);
  algorithm
    when {time >= 0.15, time >= 0.55} then
      level := 3;
    elsewhen {time >= 0.3, time >= 0.85} then
      level := -1;
    end when;
  equation
    der(area) = level;
    annotation(experiment(StopTime = 1));
  end ElseWhenStatements;

  model AssertInIfEquation "an assert inside an if-equation is checked only in its branch"
    Real x = time;
  equation
    if time < 0.5 then
      assert(x < 0.6, "checked before 0.5 only");
    else
      assert(x >= 0.4, "checked from 0.5 on");
    end if;
    annotation(experiment(StopTime = 1));
  end AssertInIfEquation;

  function mustNotRun "called only in a branch that is never taken"
    input Real u;
    output Real y;
  algorithm
    assert(false, "a branch that is not taken was evaluated");
    y := u;
  end mustNotRun;

  model IfExpressionBranch "an if-expression evaluates the branch it takes (section 3.6.5)"
    parameter Boolean useF = false;
    Real y = if useF then mustNotRun(time) else 2*time;
    Real z = if time > 2 then mustNotRun(time) else time;
    annotation(experiment(StopTime = 1));
  end IfExpressionBranch;
  model DiscreteByEquation "invalid: a Real declared discrete must be assigned in a
    when-clause (section 4.5.3), not by a binding equation"
    Integer n(start = 0);
    discrete Real twice = 2*n;
  equation
    when sample(0, 0.25) then
      n = pre(n) + 1;
    end when;
    annotation(experiment(StopTime = 1));
  end DiscreteByEquation;
end WhenEvents;
