package Init
  model SteadyState "initial equation der(x) = 0: x(0) = u/a"
    parameter Real a = 2;
    parameter Real u = 3;
    parameter Real k = 0.5;
    Real x;
    Real y(start = 1, fixed = true);
  initial equation
    der(x) = 0;
  equation
    der(x) = -a*x + u + k*y;
    der(y) = -y;
  end SteadyState;
  model FromParameter "initial equation x = 2*p"
    parameter Real p = 1.5;
    Real x;
  initial equation
    x = 2*p;
  equation
    der(x) = -x;
  end FromParameter;
  model StartFixed "fixed=true uses start; fixed=false start is a guess for the initial system"
    Real x(start = 3, fixed = true);
    Real z(start = 7, fixed = false);
  initial equation
    z = x + 1;
  equation
    der(x) = -x;
    der(z) = 0;
  end StartFixed;
end Init;
