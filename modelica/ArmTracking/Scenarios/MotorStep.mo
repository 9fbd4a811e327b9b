within ArmTracking.Scenarios;
model MotorStep
  "Scenario motor_step (figures 2.9-2.12): 1 V step, then a load torque from t = 0.5 s"
  parameter Units.Resistance plant_R = 3.5 "Plant: armature resistance (Table 3.1 inaccurate 3.5, accurate 4)";
  parameter Units.Inductance plant_L = 1.3e-3 "Plant: armature inductance (Table 3.1: 1.3e-3 / 2.4e-3)";
  parameter Units.TorqueConstant plant_K = 0.047 "Plant: motor constant Kb = Km = K (Table 3.1: 0.047 / 0.053)";
  parameter Units.Inertia plant_Jm = 3.3e-6 "Plant: rotor inertia (Table 3.1: 3.3e-6 / 4.2e-6)";
  parameter Units.RotationalDampingConstant plant_Bm = 1e-4 "Plant: rotor damping (Table 3.1: 1e-4 / 1e-3)";
  parameter Units.GearRatio plant_r = 50 "Gear ratio between the motor and the load torque";
  parameter Units.Voltage step_v = 1 "Voltage step height";
  parameter Units.Time step_startTime = 0 "Voltage step time";
  parameter Units.Torque load_tau = 0.5 "Load torque on the gear's load side";
  parameter Units.Time load_startTime = 0.5 "Time at which the load torque is applied";
  Sources.VoltageStep step(height=step_v, startTime=step_startTime) "Voltage step";
  Components.DCMotor motor(R=plant_R, L=plant_L, Kb=plant_K, Km=plant_K, Jm=plant_Jm, Bm=plant_Bm, theta_m(fixed=true), w_m(fixed=true)) "Motor";
  Components.IdealGear gear(r=plant_r) "Gear";
  Sources.DisturbanceStep loadStep(tau_d=load_tau, startTime=load_startTime) "Load torque switched on at load_startTime";
  Components.Disturbance load "Load torque on the gear's load side (opposes the motion)";
  output Real theta_m(unit="rad") "Motor angle";
  output Real w_m(unit="rad/s") "Motor angular velocity";
  output Real i_a(unit="A") "Armature current";
  output Real tau_m(unit="N.m") "Motor torque Km*i_a";
  output Real v(unit="V") "Motor voltage";
  output Real tau_L(unit="N.m") "Load torque on the gear's load side";
equation
  connect(step.v, motor.v);
  connect(motor.flange, gear.flange_a);
  connect(gear.flange_b, load.flange);
  connect(loadStep.tau, load.tau_d);
  theta_m = motor.theta_m;
  w_m = motor.w_m;
  i_a = motor.i_a;
  tau_m = motor.tau_m;
  v = motor.v;
  tau_L = load.tau_d;
  annotation(experiment(StopTime=1, Interval=1e-4, Tolerance=1e-8),
    Documentation(info="<html><p>Scenario motor_step (figures 2.9-2.12): 1 V step at t = 0, 0.5 N.m load torque on the load side of a 50:1 gear from t = 0.5 s (the thesis does not state the ratio; 50:1 reproduces 4.7 rad/s and 0.22 A)</p></html>"));
end MotorStep;
