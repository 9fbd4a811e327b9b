within ArmTracking.Scenarios;
model MotorPDStep
  "Scenario motor_pd_step (figure 3.3): PD-controlled motor, 1 rad reference step"
  parameter Units.Resistance plant_R = 3.5 "Plant: armature resistance (Table 3.1 inaccurate 3.5, accurate 4)";
  parameter Units.Inductance plant_L = 1.3e-3 "Plant: armature inductance (Table 3.1: 1.3e-3 / 2.4e-3)";
  parameter Units.TorqueConstant plant_K = 0.047 "Plant: motor constant Kb = Km = K (Table 3.1: 0.047 / 0.053)";
  parameter Units.Inertia plant_Jm = 3.3e-6 "Plant: rotor inertia (Table 3.1: 3.3e-6 / 4.2e-6)";
  parameter Units.RotationalDampingConstant plant_Bm = 1e-4 "Plant: rotor damping (Table 3.1: 1e-4 / 1e-3)";
  parameter Units.ProportionalGain pd_Kp = 9.42 "PD proportional gain (Appendix B)";
  parameter Units.DerivativeGain pd_Kd = 0.0345 "PD derivative gain (Appendix B)";
  parameter Units.Angle ref_height = 1 "Reference step height (motor angle)";
  parameter Units.Time ref_startTime = 0 "Reference step time";
  parameter Units.Time ref_riseTime = 0
    "0: ideal step with dy = 0, so the PD's derivative acts on the measured speed only (2 % settling 25 ms); a short smooth rise (e.g. 1e-4 s) approximates a PD on the error including the step's impulse (19 ms)";
  Sources.Step ref(height=ref_height, startTime=ref_startTime, riseTime=ref_riseTime) "Reference step";
  Controllers.PD pd(Kp=pd_Kp, Kd=pd_Kd) "PD controller";
  Components.DCMotor motor(R=plant_R, L=plant_L, Kb=plant_K, Km=plant_K, Jm=plant_Jm, Bm=plant_Bm, theta_m(fixed=true), w_m(fixed=true)) "Motor, free shaft";
  output Real theta_m(unit="rad") "Motor angle";
  output Real w_m(unit="rad/s") "Motor angular velocity";
  output Real i_a(unit="A") "Armature current";
  output Real tau_m(unit="N.m") "Motor torque Km*i_a";
  output Real v(unit="V") "Motor voltage (= PD output)";
  output Real theta_ref(unit="rad") "Reference motor angle";
equation
  connect(ref.y, pd.ref);
  connect(ref.dy, pd.dref);
  connect(motor.theta_m, pd.theta);
  connect(motor.w_m, pd.w);
  connect(pd.u, motor.v);
  theta_m = motor.theta_m;
  w_m = motor.w_m;
  i_a = motor.i_a;
  tau_m = motor.tau_m;
  v = motor.v;
  theta_ref = ref.y;
  annotation(experiment(StopTime=0.1, Interval=1e-4, Tolerance=1e-8),
    Documentation(info="<html><p>Scenario motor_pd_step (figure 3.3): PD-controlled motor, no load, 1 rad reference step at t = 0 (expected: 2 % settling about 20 ms, no overshoot)</p></html>"));
end MotorPDStep;
