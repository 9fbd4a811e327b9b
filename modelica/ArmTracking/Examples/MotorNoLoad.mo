within ArmTracking.Examples;
model MotorNoLoad "DC motor alone on a 1 V step, free shaft: steady speed Km/(R Bm + Kb Km) = 18.37 rad/s, current 0.039 A"
  Sources.VoltageStep step(height=1, startTime=0) "1 V step at t = 0";
  Components.DCMotor motor(theta_m(fixed=true), w_m(fixed=true)) "Motor with the thesis's parameters, free shaft";
  output Real theta_m(unit="rad") "Rotor angle";
  output Real w_m(unit="rad/s") "Rotor speed";
  output Real i_a(unit="A") "Armature current";
  output Real tau_m(unit="N.m") "Motor torque";
equation
  connect(step.v, motor.v);
  theta_m = motor.theta_m;
  w_m = motor.w_m;
  i_a = motor.i_a;
  tau_m = motor.tau_m;
  annotation(experiment(StopTime=0.5, Interval=1e-4, Tolerance=1e-8));
end MotorNoLoad;
