package InnerOuter
  model Source
    outer parameter Real k;
    Real y;
  equation
    y = k*time;
  end Source;
  model UsesInnerOuter
    inner parameter Real k = 2;
    Source s;
  end UsesInnerOuter;
end InnerOuter;
