model StateRestore "state events with reinit, a sampled clock and a smooth state: every kind of state the runtime keeps"
  parameter Real e = 0.8 "coefficient of restitution";
  Real h(start = 1.0, fixed = true) "height";
  Real v(start = 0.0, fixed = true) "velocity";
  Real x(start = 1.0, fixed = true) "a smooth decay";
  discrete Real count(start = 0, fixed = true) "ticks of the clock";
  discrete Real held(start = 0, fixed = true) "h sampled by the clock";
  output Real y "h + x + held";
equation
  der(h) = v;
  der(v) = -9.81;
  der(x) = -0.7 * x + 0.2 * sin(3 * time);
  when h <= 0 then
    reinit(v, -e * pre(v));
  end when;
  when sample(0.0, 0.13) then
    count = pre(count) + 1;
    held = h;
  end when;
  y = h + x + held;
  annotation(experiment(StopTime = 3.0, Tolerance = 1e-8));
end StateRestore;
