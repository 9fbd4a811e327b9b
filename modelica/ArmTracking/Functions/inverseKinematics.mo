within ArmTracking.Functions;
function inverseKinematics
  "Joint angles {q1, q2} for an end-effector position (eqs 2.4-2.5; q2 = acos(..) >= 0, atan2 used for the quadrant-correct tan^-1)"
  input Units.Position x "End-effector x";
  input Units.Position y "End-effector y";
  input Units.Length a1 "Length of link 1";
  input Units.Length a2 "Length of link 2";
  output Units.Angle q[2] "{q1, q2}";
protected
  Real c2 "cos(q2), clamped to [-1, 1] for unreachable points";
  Real s2 "sin(q2) >= 0";
algorithm
  c2 := (x*x + y*y - a1*a1 - a2*a2)/(2*a1*a2);
  c2 := min(1, max(-1, c2));
  s2 := sqrt(1 - c2*c2);
  q := {atan2(y, x) - atan2(a2*s2, a1 + a2*c2), acos(c2)};
end inverseKinematics;
