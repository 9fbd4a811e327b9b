within ArmTracking.Scenarios;
partial model PartialArmOTC
  "ArmOTC without its network (ArmOTC: steepest descent, ArmOTCLM: Levenberg-Marquardt)"
  // Table 3.1 plant, switched pick-and-place reference (second pattern never followed unless
  // ref_switchTime is set: the generalisation study) and disturbance from PartialArmLearning
  extends PartialArmLearning;
  parameter Units.ProportionalGain pd_Kp = 9.42 "PD proportional gain (Appendix B)";
  parameter Units.DerivativeGain pd_Kd = 0.0345 "PD derivative gain (Appendix B)";
  parameter Units.Length ctrl_a1 = 0.25 "Computed-torque controller's copy of a1";
  parameter Units.Length ctrl_a2 = 0.15 "Computed-torque controller's copy of a2";
  parameter Units.Mass ctrl_m1 = 1.95 "Computed-torque controller's copy of m1";
  parameter Units.Mass ctrl_m2 = 0.93 "Computed-torque controller's copy of m2";
  parameter Units.Inertia ctrl_I1 = 0.098 "Computed-torque controller's copy of I1";
  parameter Units.Inertia ctrl_I2 = 0.098 "Computed-torque controller's copy of I2";
  parameter Units.Acceleration ctrl_g = 9.81 "Computed-torque controller's copy of g";
  parameter Units.GearRatio ctrl_r1 = 90 "Computed-torque controller's copy of the shoulder gear ratio";
  parameter Units.GearRatio ctrl_r2 = 220 "Computed-torque controller's copy of the elbow gear ratio";
  parameter Units.Resistance ctrl_R = 3.5 "Feed-forward controller's copy of R (Table 3.1 'inaccurate')";
  parameter Units.Inductance ctrl_L = 1.3e-3 "Feed-forward controller's copy of L";
  parameter Units.TorqueConstant ctrl_K = 0.047 "Feed-forward controller's copy of Kb = Km";
  parameter Units.Inertia ctrl_Jm = 3.3e-6 "Feed-forward controller's copy of Jm";
  parameter Units.RotationalDampingConstant ctrl_Bm = 1e-4 "Feed-forward controller's copy of Bm";
  Controllers.PD pd1(Kp=pd_Kp, Kd=pd_Kd) "Shoulder motor PD";
  Controllers.PD pd2(Kp=pd_Kp, Kd=pd_Kd) "Elbow motor PD";
  Controllers.ComputedTorque ctc(a1=ctrl_a1, a2=ctrl_a2, m1=ctrl_m1, m2=ctrl_m2, I1=ctrl_I1, I2=ctrl_I2, g=ctrl_g,
    r1=ctrl_r1, r2=ctrl_r2) "Computed-torque disturbance rejection (eq 3.9) from the measured joint angles";
  Components.TorqueSource ctcTorque1 "Adds computed torque + network torque on the shoulder motor rotor";
  Components.TorqueSource ctcTorque2 "Adds computed torque + network torque on the elbow motor rotor";
  Controllers.FeedForward ffc1(R=ctrl_R, L=ctrl_L, Kb=ctrl_K, Km=ctrl_K, Jm=ctrl_Jm, Bm=ctrl_Bm) "Shoulder feed-forward (inverse of eq 2.30)";
  Controllers.FeedForward ffc2(R=ctrl_R, L=ctrl_L, Kb=ctrl_K, Km=ctrl_K, Jm=ctrl_Jm, Bm=ctrl_Bm) "Elbow feed-forward (inverse of eq 2.30)";
  output Real tau_ctc1(unit="N.m") "Computed torque (without the network's) on the shoulder motor rotor";
  output Real tau_ctc2(unit="N.m") "Computed torque (without the network's) on the elbow motor rotor";
  output Real u_ff1(unit="V") "Shoulder feed-forward voltage";
  output Real u_ff2(unit="V") "Elbow feed-forward voltage";
  output Real nn_y1(unit="N.m") "Network torque added on the shoulder motor rotor";
  output Real nn_y2(unit="N.m") "Network torque added on the elbow motor rotor";
  output Real nn_E(unit="V2") "Performance index (u_pd1 + u_ff1)^2 + (u_pd2 + u_ff2)^2";
equation
  connect(ref.y, pd1.ref);
  connect(ref.dy, pd1.dref);
  connect(motor1.theta_m, pd1.theta);
  connect(motor1.w_m, pd1.w);
  connect(ref.y, pd2.ref);
  connect(ref.dy, pd2.dref);
  connect(motor2.theta_m, pd2.theta);
  connect(motor2.w_m, pd2.w);
  u_pd1 = pd1.u;
  u_pd2 = pd2.u;
  nn_E = (pd1.u + ffc1.u)^2 + (pd2.u + ffc2.u)^2;
  connect(ref.dy, ffc1.dref);
  connect(ref.d2y, ffc1.d2ref);
  connect(ref.d3y, ffc1.d3ref);
  connect(ref.dy, ffc2.dref);
  connect(ref.d2y, ffc2.d2ref);
  connect(ref.d3y, ffc2.d3ref);
  motor1.v = pd1.u + ffc1.u;
  motor2.v = pd2.u + ffc2.u;
  connect(arm.q1, ctc.theta1);
  connect(arm.q2, ctc.theta2);
  ctcTorque1.tau = ctc.tau1 + nn_y1;
  ctcTorque2.tau = ctc.tau2 + nn_y2;
  connect(ctcTorque1.flange, motor1.flange);
  connect(ctcTorque2.flange, motor2.flange);
  tau_ctc1 = ctc.tau1;
  tau_ctc2 = ctc.tau2;
  u_ff1 = ffc1.u;
  u_ff2 = ffc2.u;
  annotation(Documentation(info="<html><p>ArmOTC without its network: plant, reference, controllers, disturbance and outputs; the network output enters through nn_y1, nn_y2 (ArmOTC: steepest descent, ArmOTCLM: Levenberg-Marquardt)</p></html>"));
end PartialArmOTC;
