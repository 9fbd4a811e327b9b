within ArmTracking.Controllers;
block ComputedTorque
  "Computed-torque disturbance rejection (eqs 3.6-3.9, Appendix C): motor-side torques D^(theta) thetaddot + h^(theta, thetadot), D^ = D/r, h^ = h/r, from the measured joint angles"
  parameter Units.Length a1 = 0.25 "Controller's copy of link 1 length";
  parameter Units.Length a2 = 0.15 "Controller's copy of link 2 length";
  parameter Units.Mass m1 = 1.95 "Controller's copy of link 1 mass";
  parameter Units.Mass m2 = 0.93 "Controller's copy of link 2 mass";
  parameter Units.Inertia I1 = 0.098 "Controller's copy of link 1 inertia (Appendix C: I = 0.0980)";
  parameter Units.Inertia I2 = 0.098 "Controller's copy of link 2 inertia (Appendix C: I = 0.0980)";
  parameter Units.Acceleration g = 9.81 "Gravity acceleration (Appendix C: constant g = 9.81)";
  parameter Units.GearRatio r1 = 90 "Controller's copy of the shoulder gear ratio";
  parameter Units.GearRatio r2 = 220 "Controller's copy of the elbow gear ratio";
  Interfaces.RealInput theta1(unit="rad") "Measured shoulder joint angle";
  Interfaces.RealInput theta2(unit="rad") "Measured elbow joint angle";
  Interfaces.RealOutput tau1(unit="N.m") "Torque to add on the shoulder motor rotor (eq 3.6)";
  Interfaces.RealOutput tau2(unit="N.m") "Torque to add on the elbow motor rotor (eq 3.6)";
  Units.AngularVelocity theta1dot "der(theta1), as in Appendix C";
  Units.AngularVelocity theta2dot "der(theta2), as in Appendix C";
  Real d11(unit="kg.m2") "d^11 = d11/r1";
  Real d12(unit="kg.m2") "d^12 = d12/r1";
  Real d21(unit="kg.m2") "d^21 = d21/r2";
  Real d22(unit="kg.m2") "d^22 = d22/r2";
  Real h11(unit="N.m") "h^1 = h1/r1";
  Real h21(unit="N.m") "h^2 = h2/r2";
equation
  // Appendix C takes der() of its inputs; in a closed model theta1 is a state of the arm,
  // so der(theta1dot) is the arm's joint acceleration and the controller closes a linear algebraic loop.
  theta1dot = der(theta1);
  theta2dot = der(theta2);
  // Appendix C writes d11 with 2*I and d12, d21, d22 with I: here I1 + I2 and I2 (identical when I1 = I2 = I).
  d11 = (1/r1)*(0.25*m1*a1*a1 + m2*(a1*a1 + 0.25*a2*a2 + a1*a2*cos(theta2)) + I1 + I2);
  d12 = (1/r1)*(m2*(0.25*a2*a2 + 0.5*a1*a2*cos(theta2)) + I2);
  d21 = (1/r2)*(m2*(0.25*a2*a2 + 0.5*a1*a2*cos(theta2)) + I2);
  d22 = (1/r2)*(m2*0.25*a2*a2 + I2);
  // Appendix C prints -(m2*a1*a2*sin(theta2)+theta1dot*theta2dot): the '+' is a slip for '*' (eq 2.28).
  h11 = (1/r1)*(-(m2*a1*a2*sin(theta2)*theta1dot*theta2dot) - (m2*a1*0.5*a2*sin(theta2)*theta2dot*theta2dot)
    + m1*g*0.5*a1*cos(theta1) + m2*g*(0.5*a2*cos(theta1 + theta2) + a1*cos(theta1)));
  h21 = (1/r2)*((m2*0.5*a1*a2*sin(theta2)*theta1dot*theta1dot) + (m2*g*0.5*a2*cos(theta1 + theta2)));
  tau1 = d11*der(theta1dot) + d12*der(theta2dot) + h11;
  tau2 = d21*der(theta1dot) + d22*der(theta2dot) + h21;
end ComputedTorque;
