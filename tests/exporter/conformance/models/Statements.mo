package Statements "Conformance models for chapter 11 (statements: for-loops) and ranges (10.4.2.1)"

  model RealRange "11.2.2: for r in 1.0 : 1.5 : 5.5 loop -- r takes 1.0, 2.5, 4.0, 5.5"
    Real s;
    Real c;
    Real v[4];
    Integer k;
  algorithm
    s := 0;
    c := 0;
    k := 0;
    v := zeros(4);
    for r in 1.0:1.5:5.5 loop
      s := s + r;
      c := c + 1;
      k := k + 1;
      v[k] := r*(1 + time);
    end for;
  end RealRange;

  model RealRangeChangingStop "the range of a for-statement need not be a parameter expression"
    Real s;
    Integer n;
  algorithm
    s := 0;
    n := 0;
    for r in 0.25:0.5:2 + time loop
      s := s + r;
      n := n + 1;
    end for;
  end RealRangeChangingStop;

  model IntegerRanges
    Integer m;
    Integer e;
    Integer k;
    Integer n;
  algorithm
    m := 0;
    for i in 10:-3:1 loop // 10, 7, 4, 1
      m := m + i;
    end for;
    e := 0;
    for i in 5:1 loop // empty
      e := e + 1;
    end for;
    n := 3;
    k := 0;
    for i in 1:n loop // the range is evaluated once, before the loop
      n := n + 1;
      k := k + 1;
    end for;
  end IntegerRanges;

  model VectorRanges "11.2.2: for i in {1, 3, 6, 7} loop -- i takes 1, 3, 6, 7"
    Real s;
    Real w;
  algorithm
    s := 0;
    for i in {1, 3, 6, 7} loop
      s := s + i;
    end for;
    w := 0;
    for x in {0.5, 1.5} loop
      w := w + x*time;
    end for;
  end VectorRanges;

  function realSum "the sum of a, a + 0.5, ... up to b"
    input Real a;
    input Real b;
    output Real y;
  algorithm
    y := 0;
    for r in a:0.5:b loop
      y := y + r;
    end for;
  end realSum;

  model FunctionRealRange
    Real y1 = realSum(1, 3);
    Real y2 = realSum(0.25, 2 + time);
  end FunctionRealRange;

  model ChangingStep "a step known only at run time is not translated"
    Real s;
    Real d = 1 + time;
  algorithm
    s := 0;
    for r in 0:d:3 loop // changing step
      s := s + r;
    end for;
  end ChangingStep;

  // ----------------------------------------- 10.4.2.1 ranges in equations
  model RangeValues
    Real w[4] = 1.0:1.5:5.5 "Real: 1.0, 2.5, 4.0, 5.5";
    Real u[3] = {r*time for r in 0.5:0.5:1.5};
    Integer iv[4] = 10:-3:1;
    Real e[0] = 3.0:1.0:2.0 "empty";
  end RangeValues;

  model RealRangeSubscript "10.5: subscripts are Integer; 1.0:3.0 is a Real vector"
    Real x[3];
  equation
    for r in 1.0:3.0 loop
      x[r] = r; // Real subscript
    end for;
  end RealRangeSubscript;

  function twoScaled "two statements: compiled, not inlined; fails for x < 0.3"
    input Real x;
    output Real y[2];
  algorithm
    assert(x >= 0.3, "twoScaled called with x < 0.3");
    y := {2*x, 3*x};
  end twoScaled;

  model ElseifCall "11.2.6: an elseif condition is evaluated only when the conditions before it are false"
    Real u = time;
    Real y;
  algorithm
    if u < 0.3 then
      y := 1;
    elseif sum(twoScaled(u)) > 4.5 then
      y := 2;
    else
      y := 3;
    end if;
  end ElseifCall;

  function halves "two statements: compiled, not inlined"
    input Real x;
    output Real y[2];
  algorithm
    y[1] := x/2;
    y[2] := x/2;
  end halves;

  model WhileCall "11.2.3: the condition of a while-loop is evaluated before every iteration"
    Real x;
    Real k;
  algorithm
    x := 8*(1 + time);
    k := 0;
    while noEvent(k < 100) and sum(halves(x)) > 1 loop
      x := x/2;
      k := k + 1;
    end while;
  end WhileCall;
end Statements;
