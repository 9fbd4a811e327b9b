within ArmTracking.Scenarios;
partial model PartialArmFEL
  "ArmFEL without its network (ArmFEL: steepest descent, ArmFELLM: Levenberg-Marquardt)"
  // the plant defaults to Table 3.1's 'accurate' values (structured uncertainty)
  extends PartialArmPlant(plant_R=4, plant_L=2.4e-3, plant_K=0.053, plant_Jm=4.2e-6, plant_Bm=1e-3,
    plant_a1=0.35, plant_a2=0.30, plant_m1=2.3, plant_m2=1.2);
  parameter Units.ProportionalGain pd_Kp = 9.42 "PD proportional gain (Appendix B)";
  parameter Units.DerivativeGain pd_Kd = 0.0345 "PD derivative gain (Appendix B)";
  parameter Units.Angle ref_offset = 0 "Pick-and-place reference: lower motor-angle level";
  parameter Units.Angle ref_amplitude = 10 "Pick-and-place reference: upper minus lower level (motor angle)";
  parameter Units.Time ref_startTime = 0 "Pick-and-place reference: start of the pattern";
  parameter Units.Time ref_holdTime = 1 "Pick-and-place reference: hold duration";
  parameter Units.Time ref_moveTime = 1.5 "Pick-and-place reference: move duration";
  parameter Units.Time ref_blendTime = 0.3 "Pick-and-place reference: blend duration at each end of a move";
  parameter Units.Torque dist_tau1 = 2 "Disturbance torque added to joint 1's load from dist_startTime (section 4.4.1: 2; 0 = no disturbance)";
  parameter Units.Torque dist_tau2 = 2 "Disturbance torque added to joint 2's load from dist_startTime (section 4.4.1: 2; 0 = no disturbance)";
  parameter Units.Time dist_startTime = 5 "Time at which the disturbance torques are switched on";
  Sources.DisturbanceStep distStep1(tau_d=dist_tau1, startTime=dist_startTime) "Joint 1 disturbance torque";
  Sources.DisturbanceStep distStep2(tau_d=dist_tau2, startTime=dist_startTime) "Joint 2 disturbance torque";
  Components.Disturbance dist1 "Adds the disturbance to joint 1's load";
  Components.Disturbance dist2 "Adds the disturbance to joint 2's load";
  Sources.PickAndPlace ref(offset=ref_offset, amplitude=ref_amplitude, startTime=ref_startTime,
    holdTime=ref_holdTime, moveTime=ref_moveTime, blendTime=ref_blendTime)
    "Pick-and-place reference, fed to both motors as in the thesis";
  Controllers.PD pd1(Kp=pd_Kp, Kd=pd_Kd) "Shoulder motor PD";
  Controllers.PD pd2(Kp=pd_Kp, Kd=pd_Kd) "Elbow motor PD";
  output Real tau_d1(unit="N.m") "Disturbance torque on joint 1";
  output Real tau_d2(unit="N.m") "Disturbance torque on joint 2";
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
  connect(distStep1.tau, dist1.tau_d);
  connect(distStep2.tau, dist2.tau_d);
  connect(dist1.flange, arm.flange_1);
  connect(dist2.flange, arm.flange_2);
  qm1_ref = ref.y;
  qm2_ref = ref.y;
  u_pd1 = pd1.u;
  u_pd2 = pd2.u;
  tau_d1 = dist1.tau_d;
  tau_d2 = dist2.tau_d;
  nn_E = pd1.u^2 + pd2.u^2;
  motor1.v = pd1.u + nn_y1;
  motor2.v = pd2.u + nn_y2;
  annotation(Documentation(info="<html><p>ArmFEL without its network: plant, reference, controllers, disturbance and outputs; the network output enters through nn_y1, nn_y2 (ArmFEL: steepest descent, ArmFELLM: Levenberg-Marquardt)</p></html>"));
end PartialArmFEL;
