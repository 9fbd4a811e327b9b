within ArmTracking.Scenarios;
partial model PartialArmFEL
  "ArmFEL without its network (ArmFEL: steepest descent, ArmFELLM: Levenberg-Marquardt)"
  // Table 3.1 plant, switched pick-and-place reference (second pattern never followed unless
  // ref_switchTime is set: the generalisation study) and disturbance from PartialArmLearning
  extends PartialArmLearning;
  parameter Units.ProportionalGain pd_Kp = 9.42 "PD proportional gain (Appendix B)";
  parameter Units.DerivativeGain pd_Kd = 0.0345 "PD derivative gain (Appendix B)";
  Controllers.PD pd1(Kp=pd_Kp, Kd=pd_Kd) "Shoulder motor PD";
  Controllers.PD pd2(Kp=pd_Kp, Kd=pd_Kd) "Elbow motor PD";
  output Real nn_y1(unit="V") "Network output added to the shoulder PD output";
  output Real nn_y2(unit="V") "Network output added to the elbow PD output";
  output Real nn_E(unit="V2") "Performance index u_pd1^2 + u_pd2^2";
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
  nn_E = pd1.u^2 + pd2.u^2;
  motor1.v = pd1.u + nn_y1;
  motor2.v = pd2.u + nn_y2;
  annotation(Documentation(info="<html><p>ArmFEL without its network: plant, reference, controllers, disturbance and outputs; the network output enters through nn_y1, nn_y2 (ArmFEL: steepest descent, ArmFELLM: Levenberg-Marquardt)</p></html>"));
end PartialArmFEL;
