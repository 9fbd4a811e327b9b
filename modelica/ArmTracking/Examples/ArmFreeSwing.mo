within ArmTracking.Examples;
model ArmFreeSwing
  "Arm2DOF alone, no joint torques: released horizontal, it swings under gravity; total energy E = K + P stays constant (check of M, h)"
  Components.Arm2DOF arm "Arm with Table 2.1 parameters, frictionless, q = 0 initially";
  output Real q1(unit="rad") "Shoulder angle";
  output Real q2(unit="rad") "Elbow angle";
  output Real x_ee(unit="m") "End-effector x";
  output Real y_ee(unit="m") "End-effector y";
  output Real energy(unit="J") "Kinetic + potential energy (constant)";
equation
  q1 = arm.q1;
  q2 = arm.q2;
  x_ee = arm.x_ee;
  y_ee = arm.y_ee;
  energy = 0.5*(arm.M[1, 1]*arm.qd1*arm.qd1 + 2*arm.M[1, 2]*arm.qd1*arm.qd2 + arm.M[2, 2]*arm.qd2*arm.qd2)
    + arm.g*(arm.m1*arm.a1/2*sin(arm.q1) + arm.m2*(arm.a1*sin(arm.q1) + arm.a2/2*sin(arm.q1 + arm.q2)));
  annotation(experiment(StopTime=5, Interval=1e-3, Tolerance=1e-8));
end ArmFreeSwing;
