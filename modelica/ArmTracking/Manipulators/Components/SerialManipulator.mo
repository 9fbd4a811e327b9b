within ArmTracking.Manipulators.Components;
model SerialManipulator
  "Serial manipulator of n joints from a standard Denavit-Hartenberg table: M(q) qdd + h(q, qd) = tau with M and h from the recursive Newton-Euler function (armature inertia and friction of the motors referred to the joints)"
  parameter Integer n(min=1) "Number of joints";
  parameter Real dh[n, 4] "Denavit-Hartenberg table, rows {theta (rad), d (m), a (m), alpha (rad)}; theta is the offset of a revolute joint, d that of a prismatic one";
  parameter Integer sigma[n] = fill(0, n) "Joint types: 0 revolute, 1 prismatic";
  parameter Real m[n](each unit="kg") "Link masses";
  parameter Real r[n, 3](each unit="m") "Centre of mass of link j in frame j";
  parameter Real I[n, 6](each unit="kg.m2") "Inertia of link j about its centre of mass in frame j: {Ixx, Iyy, Izz, Ixy, Iyz, Ixz}";
  parameter Real Jm[n](each unit="kg.m2") = zeros(n) "Motor (armature) inertias, motor side";
  parameter Real G[n](each unit="1") = ones(n) "Gear ratios (motor speed / joint speed)";
  parameter Real B[n](each unit="N.m.s/rad") = zeros(n) "Motor viscous friction, motor side (G^2 B at the joint)";
  parameter Real Tc[n, 2](each unit="N.m") = zeros(n, 2) "Motor Coulomb friction, motor side, {for qd > 0, for qd < 0} (|G| Tc at the joint)";
  parameter Boolean coulomb = true "Coulomb friction Tc acts in the motion (false: a frictionless-at-rest motion; Tc is still a parameter for the functions)";
  parameter Real gravity[3](each unit="m/s2") = {0, 0, -9.81} "Gravity acceleration in the base frame";
  parameter Real q_start[n] = zeros(n) "Initial joint coordinates (rad or m)";
  parameter Real qd_start[n] = zeros(n) "Initial joint velocities";
  ArmTracking.Interfaces.RealInput tau[n] "Joint torques (forces), link side of the gears";
  ArmTracking.Interfaces.RealOutput q[n](start=q_start, each fixed=true) "Joint coordinates";
  ArmTracking.Interfaces.RealOutput qd[n](start=qd_start, each fixed=true) "Joint velocities";
  ArmTracking.Interfaces.RealOutput p_ee[3](each unit="m") "End-effector position in the base frame";
  Real qdd[n] "Joint accelerations";
  Real M[n, n] "Inertia matrix, armature inertias included";
  Real h[n] "Coriolis, centrifugal, gravity and friction torques rne(q, qd, 0)";
  Real T_ee[4, 4] "End-effector pose in the base frame";
equation
  der(q) = qd;
  der(qd) = qdd;
  M = Functions.inertiaMatrix(dh, sigma, m, r, I, Jm, G, q);
  h = Functions.rne(dh, sigma, m, r, I, Jm, G, B, if coulomb then Tc else zeros(n, 2), gravity, q, qd, zeros(n));
  M*qdd + h = tau;
  T_ee = Functions.forwardKinematics(dh, sigma, q);
  p_ee = T_ee[1:3, 4];
end SerialManipulator;
