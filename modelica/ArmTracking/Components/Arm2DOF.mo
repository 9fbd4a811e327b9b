within ArmTracking.Components;
model Arm2DOF
  "Planar 2-DOF elbow arm of Table 2.1, eqs 2.28-2.29 (gravity g along y in the arm's plane), M(q) qdd + h + friction = flange torques; separate link inertias I1, I2; optional joint friction and tip payload"
  parameter Units.Length a1 = 0.25 "Length of link 1 (shoulder to elbow), Table 2.1";
  parameter Units.Length a2 = 0.15 "Length of link 2 (elbow to end-effector), Table 2.1";
  parameter Units.Mass m1 = 1.95 "Mass of link 1 (centre of mass at a1/2)";
  parameter Units.Mass m2 = 0.93 "Mass of link 2 (centre of mass at a2/2)";
  parameter Units.Inertia I1 = 0.098
    "Inertia I33 of link 1 about its centre of mass, Table 2.1";
  parameter Units.Inertia I2 = 0.098
    "Inertia I33 of link 2 about its centre of mass: Table 2.1 prints 0.980, a slip for 0.0980 (Appendix C uses I = 0.0980 for both links)";
  parameter Units.Acceleration g = 9.81 "Gravity acceleration, acting along -y (potential energy m g y, eqs 2.19/2.25)";
  parameter Units.RotationalDampingConstant b1 = 0 "Viscous friction of joint 1 (unmodelled dynamics, default 0)";
  parameter Units.RotationalDampingConstant b2 = 0 "Viscous friction of joint 2 (unmodelled dynamics, default 0)";
  parameter Units.Torque tauC1 = 0 "Coulomb friction torque of joint 1 (smooth, tauC1*tanh(qd1/w_c); default 0)";
  parameter Units.Torque tauC2 = 0 "Coulomb friction torque of joint 2 (smooth, tauC2*tanh(qd2/w_c); default 0)";
  parameter Units.AngularVelocity w_c = 0.01 "Velocity scale of the smooth (tanh) Coulomb friction";
  parameter Units.Mass mL = 0 "Point payload mass at the end-effector (default 0)";
  parameter Units.Time t_payload = 0 "Time from which the payload mL is carried (a sudden payload change)";
  parameter Units.Angle q1_start = 0 "Initial shoulder angle (0: link 1 along x, i.e. horizontal)";
  parameter Units.Angle q2_start = 0 "Initial elbow angle";
  parameter Units.AngularVelocity qd1_start = 0 "Initial shoulder angular velocity";
  parameter Units.AngularVelocity qd2_start = 0 "Initial elbow angular velocity";
  Interfaces.Flange flange_1 "Shoulder joint (torque tau1 acting on the arm)";
  Interfaces.Flange flange_2 "Elbow joint (torque tau2 acting on link 2 relative to link 1)";
  Interfaces.RealOutput q1(unit="rad", start=q1_start, fixed=true) "Shoulder joint angle theta1";
  Interfaces.RealOutput q2(unit="rad", start=q2_start, fixed=true) "Elbow joint angle theta2";
  Interfaces.RealOutput x_ee(unit="m") "End-effector x = a1 cos q1 + a2 cos(q1+q2)";
  Interfaces.RealOutput y_ee(unit="m") "End-effector y = a1 sin q1 + a2 sin(q1+q2)";
  Units.AngularVelocity qd1(start=qd1_start, fixed=true) "Shoulder angular velocity";
  Units.AngularVelocity qd2(start=qd2_start, fixed=true) "Elbow angular velocity";
  Units.AngularAcceleration qdd1 "Shoulder angular acceleration";
  Units.AngularAcceleration qdd2 "Elbow angular acceleration";
  Units.Torque tau1 "Joint torque applied to joint 1 (= M qdd + h + friction, row 1)";
  Units.Torque tau2 "Joint torque applied to joint 2";
  Units.Mass mP "Payload currently carried";
  Units.Inertia M[2, 2] "Inertia matrix D(q), d11 d12; d21 d22 (eq 3.8)";
  Units.Torque h[2] "Coriolis, centrifugal and gravity torques h(q, qd)";
  Units.Torque tau_f[2] "Joint friction torques";
  Real c1 "cos q1";
  Real c2 "cos q2";
  Real s2 "sin q2";
  Real c12 "cos(q1+q2)";
  Real k(unit="kg.m2") "m2 a1 a2/2 + mP a1 a2: coefficient of the velocity-product terms";
equation
  if time >= t_payload then
    mP = mL;
  else
    mP = 0;
  end if;
  q1 = flange_1.phi;
  q2 = flange_2.phi;
  tau1 = flange_1.tau;
  tau2 = flange_2.tau;
  der(q1) = qd1;
  der(q2) = qd2;
  qdd1 = der(qd1);
  qdd2 = der(qd2);
  c1 = cos(q1);
  c2 = cos(q2);
  s2 = sin(q2);
  c12 = cos(q1 + q2);
  k = m2*a1*a2/2 + mP*a1*a2;
  // Eqs 2.28-2.29 with rho*ABC/12*(A^2+B^2) = I1 (link 1) and I2 (link 2); the payload is a point mass at the tip.
  M = [m1*a1*a1/4 + I1 + m2*(a1*a1 + a2*a2/4 + a1*a2*c2) + I2 + mP*(a1*a1 + a2*a2 + 2*a1*a2*c2),
       m2*(a2*a2/4 + a1*a2/2*c2) + I2 + mP*(a2*a2 + a1*a2*c2);
       m2*(a2*a2/4 + a1*a2/2*c2) + I2 + mP*(a2*a2 + a1*a2*c2),
       m2*a2*a2/4 + I2 + mP*a2*a2];
  h = {-k*s2*(2*qd1*qd2 + qd2*qd2) + g*((m1/2 + m2 + mP)*a1*c1 + (m2/2 + mP)*a2*c12),
       k*s2*qd1*qd1 + g*(m2/2 + mP)*a2*c12};
  tau_f = {b1*qd1 + tauC1*Functions.smoothSign(qd1/w_c), b2*qd2 + tauC2*Functions.smoothSign(qd2/w_c)};
  M*{qdd1, qdd2} + h + tau_f = {tau1, tau2};
  x_ee = a1*c1 + a2*c12;
  y_ee = a1*sin(q1) + a2*sin(q1 + q2);
end Arm2DOF;
