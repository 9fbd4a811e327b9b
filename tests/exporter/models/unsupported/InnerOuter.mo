package InnerOuter
  function Twice
    input Real u;
    output Real y;
  algorithm
    y := 2*u;
  end Twice;
  model Source
    outer function f = Twice;
    Real y;
  equation
    y = f(time);
  end Source;
  model UsesInnerOuter
    inner function f = Twice;
    Source s;
  end UsesInnerOuter;
end InnerOuter;
