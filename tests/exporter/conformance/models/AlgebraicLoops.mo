package AlgebraicLoops "nonlinear algebraic loops and implicit derivatives (MLS 8.4: equations are acausal)"
  model ImplicitDAE "index-1 DAE: a linear system in two derivatives, an implicit derivative, a cubic"
    parameter Real a = 0.5;
    Real x1(start = 1, fixed = true);
    Real x2(start = 0, fixed = true);
    Real x3(start = 0, fixed = true);
    Real d "der(x3), given only implicitly";
    Real y "real root of y^3 + y = x1";
  equation
    der(x1) + 0.5*der(x2) = -x1 + 0.2*y;
    0.4*der(x1) + der(x2) = -2*x2 + cos(3*time);
    d + a*sin(d) = 1 - x3 - 0.5*x1;
    der(x3) = d;
    y^3 + y = x1;
    annotation(experiment(StopTime = 5));
  end ImplicitDAE;

  model LosesSolution "y^2 + 0.2*sin(y) = 1 - time has no real solution after tc = 1 - min_y(...)"
    Real x(start = 0, fixed = true);
    Real y(start = 1);
  equation
    der(x) = y;
    y^2 + 0.2*sin(y) = 1 - time;
    annotation(experiment(StopTime = 2));
  end LosesSolution;
end AlgebraicLoops;
