within ArmTracking.Scenarios;
model ArmNNLewis
  "Scenario arm_nnlewis: Lewis-Yesildirek-Liu neural controller, Table 3.1 plant, 2 N.m from 5 s"
  extends PartialArmLearning;
  parameter Real nn_Lambda(unit="1/s") = 100 "Filtered error r = de/dt + Lambda e";
  parameter Real nn_Kv1(unit="N.m.s/rad") = 2e-2 "Gain on the shoulder motor's filtered error";
  parameter Real nn_Kv2(unit="N.m.s/rad") = 5e-3 "Gain on the elbow motor's filtered error";
  parameter Integer nn_nh = 6 "Hidden neurons [1]";
  parameter Real nn_F(unit="1") = 1 "Output-layer adaptation gain";
  parameter Real nn_G(unit="1") = 10 "Hidden-layer adaptation gain";
  parameter Real nn_kappa(unit="1") = 0.01 "e-modification gain";
  parameter Real nn_Kz(unit="N.m.s/rad") = 1e-4 "Robustifying gain";
  parameter Real nn_Zb(unit="1") = 1 "Bound assumed on the ideal weights' norm";
  parameter Real nn_V_scale(unit="1") = 0.5 "Amplitude of the initial hidden-layer weights";
  parameter Units.Angle nn_eScale = 0.1 "Input scale of the errors";
  parameter Units.AngularVelocity nn_deScale = 1 "Input scale of the error rates";
  parameter Units.Angle nn_xScale = 10 "Input scale of the desired angle";
  parameter Units.AngularVelocity nn_dxScale = 10 "Input scale of the desired velocity";
  parameter Units.AngularAcceleration nn_d2xScale = 30 "Input scale of the desired acceleration";
  parameter Units.Resistance ctrl_R = 3.5 "Controller's copy of the armature resistance (Table 3.1 inaccurate)";
  parameter Units.TorqueConstant ctrl_Km = 0.047 "Controller's copy of the torque constant (Table 3.1 inaccurate)";
  Neural.NNLewis nn(nx=7, nh=nn_nh, Kv={nn_Kv1, nn_Kv2}, F=nn_F, G=nn_G, kappa=nn_kappa, Kz=nn_Kz,
    Zb=nn_Zb, V_scale=nn_V_scale)
    "Lewis network: x = scaled errors, error rates, desired angle, velocity, acceleration";
  output Real r1(unit="rad/s") "Shoulder filtered error";
  output Real r2(unit="rad/s") "Elbow filtered error";
  output Real nn_y1(unit="N.m") "Network torque of the shoulder motor";
  output Real nn_y2(unit="N.m") "Network torque of the elbow motor";
  output Real nn_normZ "Frobenius norm of the weights";
  // Gains (measured over 20 s, Table 3.1 plant, 2 N.m from 5 s; RMS error of period 4, shoulder / elbow):
  // Lambda 50, Kv {1e-2, 2e-3}, F 0.02, G 0.5: 6.7e-3 / 1.0e-2 rad; F 0.1, G 2: 1.9e-3 / 2.2e-3;
  // Lambda 100, Kv {2e-2, 5e-3}, F 0.1, G 2: 8.7e-4 / 1.1e-3; F 0.3, G 5: 3.4e-4 / 3.7e-4;
  // F 1, G 10 (the defaults): 1.0e-4 / 1.1e-4, peak voltage 11.5 V. Kv r alone (W = 0) is a PD of
  // stiffness Kv Lambda = 2 and 0.5 N.m/rad on the motor side, closed-loop poles of the rotor
  // plus reflected link inertia (7.4e-5 and 6.8e-6 kg.m2) well below the electrical pole R/L.
  // u_pd1, u_pd2 (PartialArmPlant) are the voltages of the Kv r terms (the PD-like part)
equation
  r1 = de1 + nn_Lambda*e1;
  r2 = de2 + nn_Lambda*e2;
  nn.r = {r1, r2};
  nn.x = {e1/nn_eScale, e2/nn_eScale, de1/nn_deScale, de2/nn_deScale,
          ref.y/nn_xScale, ref.dy/nn_dxScale, ref.d2y/nn_d2xScale};
  // Torque -> voltage: the feed-forward inverse of the armature equation (the electrical part of
  // the motor model behind eq. 3.10), v = (R/Km) tau with the controller's Table 3.1 copies, the
  // inductance left out (L/R = 0.6 ms, far faster than the tracking loop). The back EMF is not
  // cancelled: it stays in the plant as a passive viscous term (Kb Km/R = 7e-4 N.m.s/rad) that the
  // network learns with the rest, and it damps the loop. Chosen over an inner current loop because
  // the thesis's controllers measure only angles and speeds, and a current loop would have to be
  // faster than the electrical pole (R/L = 1.7e3 1/s), making the model stiffer for no gain here:
  // the mismatch of R and Km (0.99 of the commanded torque) is a gain error Kv and the network absorb.
  motor1.v = (ctrl_R/ctrl_Km)*nn.tau[1];
  motor2.v = (ctrl_R/ctrl_Km)*nn.tau[2];
  u_pd1 = (ctrl_R/ctrl_Km)*nn_Kv1*r1;
  u_pd2 = (ctrl_R/ctrl_Km)*nn_Kv2*r2;
  nn_y1 = nn.y[1];
  nn_y2 = nn.y[2];
  nn_normZ = nn.normZ;
  annotation(Documentation(info="<html><p>Scenario arm_nnlewis (issue 11 point 4): Lewis-Yesildirek-Liu neural controller on the motor angles, torque command turned into a voltage by the static inverse of the armature equation with the controller's Table 3.1 copies; no PD, no offline training; Table 3.1 plant and 2 N.m from 5 s.</p></html>"),
    experiment(StopTime=10, Interval=1e-3, Tolerance=1e-6));
end ArmNNLewis;
