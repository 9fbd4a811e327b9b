package Interface
  model Tunable "first-order lag, tunable parameters"
    parameter Real k(unit = "1") = 2 "gain";
    parameter Real T(unit = "s") = 0.5 "time constant";
    parameter Real x0 = 0 "initial value";
    Real x(start = x0, fixed = true);
  equation
    T*der(x) = k - x;
  end Tunable;
  model InOut "top-level input and outputs"
    input Real u(start = 0) "driving input";
    output Real y "integral of u";
    output Real ydirect "3*u";
    Real x(start = 0, fixed = true);
  equation
    der(x) = u;
    y = x;
    ydirect = 3*u;
  end InOut;
end Interface;
