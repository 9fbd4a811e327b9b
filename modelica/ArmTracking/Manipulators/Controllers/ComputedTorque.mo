within ArmTracking.Manipulators.Controllers;
block ComputedTorque
  "Computed-torque control for n joints: tau = M^(q) v + h^(q, qd) = rne^(q, qd, v), v = qdd_ref + Kd (qd_ref - qd) + Kp (q_ref - q), with the controller's own copy of the manipulator's parameters"
  parameter Integer n(min=1) "Number of joints";
  parameter Real Kp[n](each unit="1/s2") "Outer-loop proportional gains (wn^2)";
  parameter Real Kd[n](each unit="1/s") "Outer-loop derivative gains (2 zeta wn)";
  parameter Real dh[n, 4] "Controller's copy of the Denavit-Hartenberg table {theta, d, a, alpha}";
  parameter Integer sigma[n] = fill(0, n) "Joint types: 0 revolute, 1 prismatic";
  parameter Real m[n](each unit="kg") "Controller's copy of the link masses";
  parameter Real r[n, 3](each unit="m") "Controller's copy of the centres of mass";
  parameter Real I[n, 6](each unit="kg.m2") "Controller's copy of the link inertias {Ixx, Iyy, Izz, Ixy, Iyz, Ixz}";
  parameter Real Jm[n](each unit="kg.m2") = zeros(n) "Controller's copy of the motor inertias";
  parameter Real G[n](each unit="1") = ones(n) "Controller's copy of the gear ratios";
  parameter Real B[n](each unit="N.m.s/rad") = zeros(n) "Controller's copy of the motor viscous friction";
  parameter Real Tc[n, 2](each unit="N.m") = zeros(n, 2) "Controller's copy of the motor Coulomb friction";
  parameter Real gravity[3](each unit="m/s2") = {0, 0, -9.81} "Controller's gravity vector";
  ArmTracking.Interfaces.RealInput q_ref[n] "Reference joint coordinates";
  ArmTracking.Interfaces.RealInput qd_ref[n] "Reference joint velocities";
  ArmTracking.Interfaces.RealInput qdd_ref[n] "Reference joint accelerations";
  ArmTracking.Interfaces.RealInput q[n] "Measured joint coordinates";
  ArmTracking.Interfaces.RealInput qd[n] "Measured joint velocities";
  ArmTracking.Interfaces.RealOutput tau[n] "Joint torques (forces)";
  Real v[n] "Commanded joint accelerations";
equation
  v = qdd_ref + Kd .* (qd_ref - qd) + Kp .* (q_ref - q);
  tau = Functions.rne(dh, sigma, m, r, I, Jm, G, B, Tc, gravity, q, qd, v);
end ComputedTorque;
