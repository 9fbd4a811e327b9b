within ArmTracking.Scenarios;
model ArmRCT
  "Scenario arm_rct: PD with a reference-compensation network (Jung and Hsia), Table 3.1 plant, 2 N.m from 5 s"
  extends PartialArmLearning;
  parameter Units.ProportionalGain pd_Kp = 9.42 "PD proportional gain (Appendix B)";
  parameter Units.DerivativeGain pd_Kd = 0.0345 "PD derivative gain (Appendix B)";
  parameter Integer nn_nh = 8 "Hidden neurons [1]";
  parameter Real nn_eta(unit="1") = 2e-4 "Learning rate";
  parameter Units.Time nn_Ts = 0.01 "Sample period of the weight updates";
  parameter Real nn_V_scale(unit="1") = 0.5 "Amplitude of the initial hidden-layer weights";
  parameter Units.Angle nn_xScale = 10 "Input scale of the desired angle";
  parameter Units.AngularVelocity nn_dxScale = 10 "Input scale of the desired velocity";
  parameter Units.AngularAcceleration nn_d2xScale = 30 "Input scale of the desired acceleration";
  Controllers.PD pd1(Kp=pd_Kp, Kd=pd_Kd) "Shoulder motor PD on the compensated reference";
  Controllers.PD pd2(Kp=pd_Kp, Kd=pd_Kd) "Elbow motor PD on the compensated reference";
  Neural.RCT nn(nx=3, nh=nn_nh, eta=nn_eta, Ts=nn_Ts, Kp=pd_Kp, Kd=pd_Kd, V_scale=nn_V_scale)
    "Reference-compensation network: x = scaled desired angle, velocity, acceleration";
  output Real nn_phi_p1(unit="rad") "Compensation of the shoulder position reference";
  output Real nn_phi_p2(unit="rad") "Compensation of the elbow position reference";
  output Real nn_phi_v1(unit="rad/s") "Compensation of the shoulder velocity reference";
  output Real nn_phi_v2(unit="rad/s") "Compensation of the elbow velocity reference";
  // u_pd1, u_pd2 (PartialArmPlant) are the training signals of the network outputs: Kp e + Kd de
equation
  nn.x = {ref.y/nn_xScale, ref.dy/nn_dxScale, ref.d2y/nn_d2xScale};
  nn.v = {u_pd1, u_pd2};
  u_pd1 = pd_Kp*e1 + pd_Kd*de1;
  u_pd2 = pd_Kp*e2 + pd_Kd*de2;
  pd1.ref = ref.y + nn.phi_p[1];
  pd1.dref = ref.dy + nn.phi_v[1];
  pd2.ref = ref.y + nn.phi_p[2];
  pd2.dref = ref.dy + nn.phi_v[2];
  connect(motor1.theta_m, pd1.theta);
  connect(motor1.w_m, pd1.w);
  connect(motor2.theta_m, pd2.theta);
  connect(motor2.w_m, pd2.w);
  motor1.v = pd1.u;
  motor2.v = pd2.u;
  nn_phi_p1 = nn.phi_p[1];
  nn_phi_p2 = nn.phi_p[2];
  nn_phi_v1 = nn.phi_v[1];
  nn_phi_v2 = nn.phi_v[2];
  annotation(Documentation(info="<html><p>Scenario arm_rct (issue 11 point 3): the PD loops of ArmPD with a reference-compensation network (Jung and Hsia) adding phi_p, phi_v to their position and velocity references, trained online on the PD output; Table 3.1 plant and 2 N.m from 5 s.</p></html>"),
    experiment(StopTime=10, Interval=1e-3, Tolerance=1e-6));
end ArmRCT;
