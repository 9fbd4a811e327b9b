within ArmTracking.Examples;
model GearedInertia
  "DC motor driving a load inertia through an ideal 50:1 gear (tests the gear and the rigid motor-load coupling): effective inertia Jm + J/r^2"
  parameter Units.GearRatio r = 50 "Gear ratio";
  parameter Units.Inertia J = 0.1 "Load inertia on the gear's load side";
  Sources.VoltageStep step(height=1, startTime=0) "1 V step at t = 0";
  Components.DCMotor motor "Motor (its angle and speed follow from the load's, which are fixed)";
  Components.IdealGear gear(r=r) "Gear";
  Components.Inertia load(J=J) "Load inertia (initial angle and speed fixed at 0)";
  output Real w_m(unit="rad/s") "Rotor speed";
  output Real w_load(unit="rad/s") "Load speed = w_m/r";
  output Real i_a(unit="A") "Armature current";
equation
  connect(step.v, motor.v);
  connect(motor.flange, gear.flange_a);
  connect(gear.flange_b, load.flange_a);
  w_m = motor.w_m;
  w_load = load.w;
  i_a = motor.i_a;
  annotation(experiment(StopTime=2, Interval=1e-3, Tolerance=1e-8));
end GearedInertia;
