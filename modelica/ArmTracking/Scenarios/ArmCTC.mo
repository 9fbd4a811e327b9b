within ArmTracking.Scenarios;
model ArmCTC
  "Scenario arm_ctc (figures 3.8-3.9): PD + computed-torque disturbance rejection"
  extends PartialArmPlant;
  parameter Units.ProportionalGain pd_Kp = 9.42 "PD proportional gain (Appendix B)";
  parameter Units.DerivativeGain pd_Kd = 0.0345 "PD derivative gain (Appendix B)";
  parameter Units.Angle ref_offset = 0 "Pick-and-place reference: lower motor-angle level";
  parameter Units.Angle ref_amplitude = 10 "Pick-and-place reference: upper minus lower level (motor angle)";
  parameter Units.Time ref_startTime = 0 "Pick-and-place reference: start of the pattern";
  parameter Units.Time ref_holdTime = 1 "Pick-and-place reference: hold duration";
  parameter Units.Time ref_moveTime = 1.5 "Pick-and-place reference: move duration";
  parameter Units.Time ref_blendTime = 0.3 "Pick-and-place reference: blend duration at each end of a move";
  parameter Units.Length ctrl_a1 = 0.25 "Computed-torque controller's copy of a1";
  parameter Units.Length ctrl_a2 = 0.15 "Computed-torque controller's copy of a2";
  parameter Units.Mass ctrl_m1 = 1.95 "Computed-torque controller's copy of m1";
  parameter Units.Mass ctrl_m2 = 0.93 "Computed-torque controller's copy of m2";
  parameter Units.Inertia ctrl_I1 = 0.098 "Computed-torque controller's copy of I1";
  parameter Units.Inertia ctrl_I2 = 0.098 "Computed-torque controller's copy of I2";
  parameter Units.Acceleration ctrl_g = 9.81 "Computed-torque controller's copy of g";
  parameter Units.GearRatio ctrl_r1 = 90 "Computed-torque controller's copy of the shoulder gear ratio";
  parameter Units.GearRatio ctrl_r2 = 220 "Computed-torque controller's copy of the elbow gear ratio";
  Sources.PickAndPlace ref(offset=ref_offset, amplitude=ref_amplitude, startTime=ref_startTime,
    holdTime=ref_holdTime, moveTime=ref_moveTime, blendTime=ref_blendTime)
    "Pick-and-place reference, fed to both motors as in the thesis";
  Controllers.PD pd1(Kp=pd_Kp, Kd=pd_Kd) "Shoulder motor PD";
  Controllers.PD pd2(Kp=pd_Kp, Kd=pd_Kd) "Elbow motor PD";
  Controllers.ComputedTorque ctc(a1=ctrl_a1, a2=ctrl_a2, m1=ctrl_m1, m2=ctrl_m2, I1=ctrl_I1, I2=ctrl_I2, g=ctrl_g,
    r1=ctrl_r1, r2=ctrl_r2) "Computed-torque disturbance rejection (eq 3.9) from the measured joint angles";
  Components.TorqueSource ctcTorque1 "Adds the computed torque on the shoulder motor rotor (eq 3.6)";
  Components.TorqueSource ctcTorque2 "Adds the computed torque on the elbow motor rotor (eq 3.6)";
  output Real tau_ctc1(unit="N.m") "Computed torque added on the shoulder motor rotor";
  output Real tau_ctc2(unit="N.m") "Computed torque added on the elbow motor rotor";
equation
  connect(ref.y, pd1.ref);
  connect(ref.dy, pd1.dref);
  connect(motor1.theta_m, pd1.theta);
  connect(motor1.w_m, pd1.w);
  connect(ref.y, pd2.ref);
  connect(ref.dy, pd2.dref);
  connect(motor2.theta_m, pd2.theta);
  connect(motor2.w_m, pd2.w);
  qm1_ref = ref.y;
  qm2_ref = ref.y;
  u_pd1 = pd1.u;
  u_pd2 = pd2.u;
  connect(pd1.u, motor1.v);
  connect(pd2.u, motor2.v);
  connect(arm.q1, ctc.theta1);
  connect(arm.q2, ctc.theta2);
  connect(ctc.tau1, ctcTorque1.tau);
  connect(ctc.tau2, ctcTorque2.tau);
  connect(ctcTorque1.flange, motor1.flange);
  connect(ctcTorque2.flange, motor2.flange);
  tau_ctc1 = ctc.tau1;
  tau_ctc2 = ctc.tau2;
  annotation(experiment(StopTime=10, Interval=1e-3, Tolerance=1e-6),
    Documentation(info="<html><p>Scenario arm_ctc (figures 3.8-3.9): PD-controlled motors plus the computed-torque disturbance rejection of eq 3.9 acting on the motor rotors</p></html>"));
end ArmCTC;
