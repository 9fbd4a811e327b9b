within ArmTracking.Manipulators.Examples;
model Planar2RBench
  "Planar2R beside the thesis's Arm2DOF: both driven by the torques of ArmTorqueDriven; the DH model's M and h evaluated at Arm2DOF's state; and the functions at the input state (q, qd, qdd)"
  extends ArmTracking.Manipulators.Examples.BenchInterface(n=2);
  parameter Units.RotationalDampingConstant b1 = 0.05 "Viscous friction of joint 1 (both arms)";
  parameter Units.RotationalDampingConstant b2 = 0.03 "Viscous friction of joint 2 (both arms)";
  parameter Units.Torque T1 = 2 "Constant shoulder torque";
  parameter Units.Torque T2 = 0.3 "Constant elbow torque";
  parameter Units.Torque A1 = 1.5 "Amplitude of the shoulder torque sinusoid";
  parameter Units.Torque A2 = 0.4 "Amplitude of the elbow torque sinusoid";
  parameter Units.AngularVelocity w1 = 3 "Angular frequency of the shoulder torque sinusoid";
  parameter Units.AngularVelocity w2 = 5 "Angular frequency of the elbow torque sinusoid";
  ArmTracking.Components.Arm2DOF arm(b1=b1, b2=b2) "The thesis's arm, eqs 2.28-2.29";
  ArmTracking.Components.TorqueSource src1 "Shoulder torque of Arm2DOF";
  ArmTracking.Components.TorqueSource src2 "Elbow torque of Arm2DOF";
  Robots.Planar2R robot(b1=b1, b2=b2) "The same arm as a DH manipulator";
  output Real tau_drive[2](each unit="N.m") "Joint torques applied to both arms";
  output Real q_arm[2](each unit="rad") "Joint angles of Arm2DOF";
  output Real M_arm[2, 2](each unit="kg.m2") "Arm2DOF's inertia matrix";
  output Real h_arm[2](each unit="N.m") "Arm2DOF's h + friction";
  output Real M_rne[2, 2](each unit="kg.m2") "inertiaMatrix of Planar2R at Arm2DOF's state";
  output Real h_rne[2](each unit="N.m") "rne(q, qd, 0) of Planar2R at Arm2DOF's state";
equation
  tau_drive = {T1 + A1*sin(w1*time), T2 + A2*sin(w2*time)};
  src1.tau = tau_drive[1];
  src2.tau = tau_drive[2];
  connect(src1.flange, arm.flange_1);
  connect(src2.flange, arm.flange_2);
  robot.tau = tau_drive;
  q_swing = robot.q;
  q_arm = {arm.q1, arm.q2};
  M_arm = arm.M;
  h_arm = arm.h + arm.tau_f;
  M_rne = Functions.inertiaMatrix(robot.dh, robot.sigma, robot.m, robot.r, robot.I, robot.Jm, robot.G,
    q_arm);
  h_rne = Functions.rne(robot.dh, robot.sigma, robot.m, robot.r, robot.I, robot.Jm, robot.G, robot.B,
    robot.Tc, robot.gravity, q_arm, {arm.qd1, arm.qd2}, zeros(2));
  tau = Functions.rne(robot.dh, robot.sigma, robot.m, robot.r, robot.I, robot.Jm, robot.G, robot.B,
    robot.Tc, robot.gravity, q, qd, qdd);
  M = Functions.inertiaMatrix(robot.dh, robot.sigma, robot.m, robot.r, robot.I, robot.Jm, robot.G, q);
  tau_g = Functions.gravityLoad(robot.dh, robot.sigma, robot.m, robot.r, robot.gravity, q);
  T = Functions.forwardKinematics(robot.dh, robot.sigma, q);
  annotation(experiment(StopTime=3, Interval=1e-3, Tolerance=1e-8));
end Planar2RBench;
