within ArmTracking.CoSimulation;
block ComputedTorqueRefAccel
  "Computed torque with the inertia term on the reference acceleration: motor-side torques (D^(theta) thetaddot_ref + h^(theta, thetadot))/r from the measured joint angles and speeds; no direct feedthrough from the plant's accelerations"
  parameter Units.Length a1 = 0.25 "Controller's copy of link 1 length";
  parameter Units.Length a2 = 0.15 "Controller's copy of link 2 length";
  parameter Units.Mass m1 = 1.95 "Controller's copy of link 1 mass";
  parameter Units.Mass m2 = 0.93 "Controller's copy of link 2 mass";
  parameter Units.Inertia I1 = 0.098 "Controller's copy of link 1 inertia";
  parameter Units.Inertia I2 = 0.098 "Controller's copy of link 2 inertia";
  parameter Units.Acceleration g = 9.81 "Controller's copy of the gravity acceleration";
  parameter Units.GearRatio r1 = 90 "Controller's copy of the shoulder gear ratio";
  parameter Units.GearRatio r2 = 220 "Controller's copy of the elbow gear ratio";
  Interfaces.RealInput theta1(unit="rad") "Measured shoulder joint angle";
  Interfaces.RealInput theta2(unit="rad") "Measured elbow joint angle";
  Interfaces.RealInput theta1dot(unit="rad/s") "Measured shoulder joint speed";
  Interfaces.RealInput theta2dot(unit="rad/s") "Measured elbow joint speed";
  Interfaces.RealInput ddqm1_ref(unit="rad/s2") "Reference acceleration of the shoulder motor angle";
  Interfaces.RealInput ddqm2_ref(unit="rad/s2") "Reference acceleration of the elbow motor angle";
  Interfaces.RealOutput tau1(unit="N.m") "Torque to add on the shoulder motor rotor";
  Interfaces.RealOutput tau2(unit="N.m") "Torque to add on the elbow motor rotor";
  Units.AngularAcceleration qdd1_ref "Shoulder joint reference acceleration ddqm1_ref/r1";
  Units.AngularAcceleration qdd2_ref "Elbow joint reference acceleration ddqm2_ref/r2";
  Real d11(unit="kg.m2") "d^11 = d11/r1";
  Real d12(unit="kg.m2") "d^12 = d12/r1";
  Real d21(unit="kg.m2") "d^21 = d21/r2";
  Real d22(unit="kg.m2") "d^22 = d22/r2";
  Real h11(unit="N.m") "h^1 = h1/r1";
  Real h21(unit="N.m") "h^2 = h2/r2";
equation
  // The reference is given on the motor side (motor angle = r * joint angle).
  qdd1_ref = ddqm1_ref/r1;
  qdd2_ref = ddqm2_ref/r2;
  // Same D^ and h^ as Controllers.ComputedTorque (Appendix C with I1 + I2 and the '*' slip fixed),
  // but the speeds are measured inputs instead of der() of the angles.
  d11 = (1/r1)*(0.25*m1*a1*a1 + m2*(a1*a1 + 0.25*a2*a2 + a1*a2*cos(theta2)) + I1 + I2);
  d12 = (1/r1)*(m2*(0.25*a2*a2 + 0.5*a1*a2*cos(theta2)) + I2);
  d21 = (1/r2)*(m2*(0.25*a2*a2 + 0.5*a1*a2*cos(theta2)) + I2);
  d22 = (1/r2)*(m2*0.25*a2*a2 + I2);
  h11 = (1/r1)*(-(m2*a1*a2*sin(theta2)*theta1dot*theta2dot) - (m2*a1*0.5*a2*sin(theta2)*theta2dot*theta2dot)
    + m1*g*0.5*a1*cos(theta1) + m2*g*(0.5*a2*cos(theta1 + theta2) + a1*cos(theta1)));
  h21 = (1/r2)*((m2*0.5*a1*a2*sin(theta2)*theta1dot*theta1dot) + (m2*g*0.5*a2*cos(theta1 + theta2)));
  // Reference instead of measured acceleration: the loop through the plant's qdd (which depends on
  // tau1, tau2 themselves) is not closed, so the block can sit in another FMU than the plant.
  tau1 = d11*qdd1_ref + d12*qdd2_ref + h11;
  tau2 = d21*qdd1_ref + d22*qdd2_ref + h21;
end ComputedTorqueRefAccel;
