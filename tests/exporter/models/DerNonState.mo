package DerNonState
  model DerOfExpr "z = der(y) for y = sin(x), x a state"
    Real x(start = 0.3, fixed = true);
    Real y;
    Real z;
    Real z2;
  equation
    der(x) = 1 + 0.5*cos(time);
    y = sin(x);
    z = der(y);
    z2 = der(der(y));
  end DerOfExpr;
  model SecondDer "der(der(th)) of a prescribed angle, as in Appendix C"
    Real th;
    Real w;
    Real a;
    Real tau;
    parameter Real J = 2;
  equation
    th = 0.5*sin(2*time);
    w = der(th);
    a = der(der(th));
    tau = J*a;
  end SecondDer;
end DerNonState;
