within ArmTracking.Examples;
model ArmTorqueDriven
  "Arm2DOF alone driven by prescribed joint torques (constant plus sinusoids; the arm swings down from horizontal): test bench of the arm dynamics against an independent integration of eqs 2.28-2.29"
  parameter Units.Torque T1 = 2 "Constant shoulder torque (below the gravity torque 5.36 N.m at q = 0: the arm swings down)";
  parameter Units.Torque T2 = 0.3 "Constant elbow torque";
  parameter Units.Torque A1 = 1.5 "Amplitude of the sinusoidal part of the shoulder torque";
  parameter Units.Torque A2 = 0.4 "Amplitude of the sinusoidal part of the elbow torque";
  parameter Units.AngularVelocity w1 = 3 "Angular frequency of the shoulder torque sinusoid";
  parameter Units.AngularVelocity w2 = 5 "Angular frequency of the elbow torque sinusoid";
  Components.Arm2DOF arm "Arm with Table 2.1 parameters, q = 0 initially, friction and payload off unless set";
  Components.TorqueSource src1 "Shoulder joint torque";
  Components.TorqueSource src2 "Elbow joint torque";
  output Real q1(unit="rad") "Shoulder angle";
  output Real q2(unit="rad") "Elbow angle";
  output Real qd1(unit="rad/s") "Shoulder angular velocity";
  output Real qd2(unit="rad/s") "Elbow angular velocity";
  output Real tau1(unit="N.m") "Torque applied to joint 1";
  output Real tau2(unit="N.m") "Torque applied to joint 2";
  output Real x_ee(unit="m") "End-effector x";
  output Real y_ee(unit="m") "End-effector y";
equation
  src1.tau = T1 + A1*sin(w1*time);
  src2.tau = T2 + A2*sin(w2*time);
  connect(src1.flange, arm.flange_1);
  connect(src2.flange, arm.flange_2);
  q1 = arm.q1;
  q2 = arm.q2;
  qd1 = arm.qd1;
  qd2 = arm.qd2;
  tau1 = arm.tau1;
  tau2 = arm.tau2;
  x_ee = arm.x_ee;
  y_ee = arm.y_ee;
  annotation(experiment(StopTime=3, Interval=1e-3, Tolerance=1e-8));
end ArmTorqueDriven;
