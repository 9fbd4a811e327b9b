within ArmTracking.Functions;
function forwardKinematics "End-effector position {x, y} of the planar 2-DOF arm (section 2.2.1, from T_2^0 of eq 2.3)"
  input Units.Angle q1 "Shoulder joint angle";
  input Units.Angle q2 "Elbow joint angle (relative to link 1)";
  input Units.Length a1 "Length of link 1";
  input Units.Length a2 "Length of link 2";
  output Units.Position p[2] "{x_ee, y_ee}: x = a1 cos q1 + a2 cos(q1+q2), y = a1 sin q1 + a2 sin(q1+q2)";
algorithm
  p := {a1*cos(q1) + a2*cos(q1 + q2), a1*sin(q1) + a2*sin(q1 + q2)};
end forwardKinematics;
