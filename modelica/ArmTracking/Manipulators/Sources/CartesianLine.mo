within ArmTracking.Manipulators.Sources;
block CartesianLine
  "Straight end-effector line, joint reference by inverse kinematics: from the pose of q_start the position moves by delta and back (hold, move, hold, move back: ArmTracking.Functions.pickAndPlace of the path parameter), the orientation kept"
  parameter Integer n(min=1) "Number of joints";
  parameter Real dh[n, 4] "Manipulator's Denavit-Hartenberg table {theta, d, a, alpha}";
  parameter Integer sigma[n] = fill(0, n) "Joint types: 0 revolute, 1 prismatic";
  parameter Integer mask[6] = {1, 1, 1, 1, 1, 1} "Task rows solved for, {x, y, z, wx, wy, wz}; as many as joints";
  parameter Real q_start[n] "Joint coordinates at the start of the line (first hold), the Newton iterations' initial guess";
  parameter Real delta[3](each unit="m") "Second hold position minus first, base frame";
  parameter Units.Time startTime = 0 "Start of the pattern";
  parameter Units.Time holdTime = 1 "Duration of each hold";
  parameter Units.Time moveTime = 1.5 "Duration of each move";
  parameter Units.Time blendTime = 0.3 "Blend at each end of a move (< moveTime/2)";
  ArmTracking.Interfaces.RealOutput q[n] "Reference joint coordinates";
  ArmTracking.Interfaces.RealOutput qd[n] "Reference joint velocities";
  ArmTracking.Interfaces.RealOutput qdd[n] "Reference joint accelerations";
  ArmTracking.Interfaces.RealOutput p[3](each unit="m") "Reference end-effector position";
protected
  Real T0[4, 4] "Pose of the first hold (forward kinematics of q_start)";
  Real s[4] "Path parameter {s, ds, d2s, d3s}, s from 0 to 1";
  Real Td[4, 4] "Reference pose";
  Real y[n, 3] "{q, qd, qdd} per joint";
equation
  T0 = Functions.forwardKinematics(dh, sigma, q_start);
  s = ArmTracking.Functions.pickAndPlace(time, 0, 1, startTime, holdTime, moveTime, blendTime);
  p = T0[1:3, 4] + s[1]*delta;
  Td = {{T0[1, 1], T0[1, 2], T0[1, 3], p[1]}, {T0[2, 1], T0[2, 2], T0[2, 3], p[2]},
        {T0[3, 1], T0[3, 2], T0[3, 3], p[3]}, {0, 0, 0, 1}};
  y = Functions.cartesianToJoint(dh, sigma, mask, Td, {s[2]*delta[1], s[2]*delta[2], s[2]*delta[3], 0, 0, 0},
    {s[3]*delta[1], s[3]*delta[2], s[3]*delta[3], 0, 0, 0}, q_start);
  q = y[:, 1];
  qd = y[:, 2];
  qdd = y[:, 3];
end CartesianLine;
