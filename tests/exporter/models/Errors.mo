package Errors
  model UnderDetermined "two unknowns, one equation"
    Real x(start = 1, fixed = true);
    Real y;
  equation
    der(x) = -x + y;
  end UnderDetermined;
  model OverDetermined "one unknown, two equations"
    Real x(start = 1, fixed = true);
  equation
    der(x) = -x;
    x = 2*time;
  end OverDetermined;
end Errors;
