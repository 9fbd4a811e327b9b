model DCMotor "armature-controlled DC motor (stiff: electrical pole near -2.7e3 1/s)"
  parameter Real R(unit = "Ohm") = 3.5 "Armature resistance";
  parameter Real L(unit = "H") = 1.3e-3 "Armature inductance";
  parameter Real K(unit = "N.m/A") = 0.047 "Torque and back-EMF constant";
  parameter Real Jm(unit = "kg.m2") = 3.3e-6 "Rotor inertia";
  parameter Real Bm(unit = "N.m.s/rad") = 1e-4 "Viscous damping";
  input Real V(unit = "V", start = 1) "Armature voltage";
  output Real w(unit = "rad/s", start = 0, fixed = true) "Rotor speed";
  Real i(unit = "A", start = 0, fixed = true) "Armature current";
  Real theta(unit = "rad", start = 0, fixed = true) "Rotor angle";
equation
  L*der(i) + R*i = V - K*w;
  Jm*der(w) + Bm*w = K*i;
  der(theta) = w;
  annotation(experiment(StartTime = 0, StopTime = 0.5, Tolerance = 1e-7, Interval = 1e-3));
end DCMotor;
