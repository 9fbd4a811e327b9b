package WhenCalls "function calls inside when-clauses (sampled learning-rule style updates)"
  function step "one update: subtract gain*g from every element"
    input Real W[2,2];
    input Real g;
    input Real gain = 0.1;
    output Real Wn[2,2];
    output Real b;
  algorithm
    for i in 1:2 loop
      for j in 1:2 loop
        Wn[i,j] := W[i,j] - gain*g;
      end for;
    end for;
    b := g;
  end step;

  model TupleInWhenEquation "(W, b) = f(pre(W), x) sampled every 0.1 s"
    discrete Real W[2,2](each start = 1);
    discrete Real bb(start = 0);
    Real x(start = 1, fixed = true);
    output Real y;
  equation
    der(x) = -x;
    y = x + W[1,1];
    when sample(0, 0.1) then
      (W, bb) = step(pre(W), x);
    end when;
  end TupleInWhenEquation;

  model CallInWhenStatement "the same update as an algorithm of when-statements"
    discrete Real W[2,2](each start = 1);
    discrete Real bb(start = 0);
    Real x(start = 1, fixed = true);
    Real xa "alias of x: aliases stay eliminated next to when-statements";
    output Real y;
  equation
    der(x) = -x;
    xa = x;
    y = xa + W[1,1];
  algorithm
    when sample(0, 0.1) then
      (W, bb) := step(pre(W), xa);
    end when;
  end CallInWhenStatement;
end WhenCalls;
