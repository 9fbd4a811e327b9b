within ArmTracking.Functions;
function jointDerivatives
  "Joint angles and their first three time derivatives from an end-effector path and its derivatives (IK 2.4-2.5 + Jacobian)"
  input Real p[2, 4] "Path: p[1,k+1] = d^k x/dt^k, p[2,k+1] = d^k y/dt^k (m, m/s, m/s2, m/s3)";
  input Units.Length a1 "Length of link 1";
  input Units.Length a2 "Length of link 2";
  output Real q[2, 4] "q[i,k+1] = d^k q_i/dt^k (rad, rad/s, rad/s2, rad/s3)";
protected
  Real qq[2] "Joint angles";
  Real s1;
  Real c1;
  Real s12;
  Real c12;
  Real det "det(J) = a1 a2 sin(q2); zero at the singular configurations q2 = 0, pi";
  Real J[2, 2] "Jacobian dp/dq";
  Real Jd[2, 2] "dJ/dt";
  Real Jdd[2, 2] "d2J/dt2";
  Real w1 "dq1/dt";
  Real w12 "dq1/dt + dq2/dt";
  Real al1 "d2q1/dt2";
  Real al12 "d2q1/dt2 + d2q2/dt2";
  Real b[2] "Right-hand side";
  Real dq[2];
  Real ddq[2];
  Real dddq[2];
algorithm
  qq := inverseKinematics(p[1, 1], p[2, 1], a1, a2);
  s1 := sin(qq[1]);
  c1 := cos(qq[1]);
  s12 := sin(qq[1] + qq[2]);
  c12 := cos(qq[1] + qq[2]);
  J := [-a1*s1 - a2*s12, -a2*s12; a1*c1 + a2*c12, a2*c12];
  det := J[1, 1]*J[2, 2] - J[1, 2]*J[2, 1];
  // dp/dt = J dq/dt
  b := {p[1, 2], p[2, 2]};
  dq := {(J[2, 2]*b[1] - J[1, 2]*b[2])/det, (-J[2, 1]*b[1] + J[1, 1]*b[2])/det};
  w1 := dq[1];
  w12 := dq[1] + dq[2];
  Jd := [-a1*c1*w1 - a2*c12*w12, -a2*c12*w12; -a1*s1*w1 - a2*s12*w12, -a2*s12*w12];
  // d2p/dt2 = J d2q/dt2 + dJ/dt dq/dt
  b := {p[1, 3], p[2, 3]} - Jd*dq;
  ddq := {(J[2, 2]*b[1] - J[1, 2]*b[2])/det, (-J[2, 1]*b[1] + J[1, 1]*b[2])/det};
  al1 := ddq[1];
  al12 := ddq[1] + ddq[2];
  Jdd := [a1*s1*w1*w1 - a1*c1*al1 + a2*s12*w12*w12 - a2*c12*al12, a2*s12*w12*w12 - a2*c12*al12;
          -a1*c1*w1*w1 - a1*s1*al1 - a2*c12*w12*w12 - a2*s12*al12, -a2*c12*w12*w12 - a2*s12*al12];
  // d3p/dt3 = J d3q/dt3 + 2 dJ/dt d2q/dt2 + d2J/dt2 dq/dt
  b := {p[1, 4], p[2, 4]} - 2*Jd*ddq - Jdd*dq;
  dddq := {(J[2, 2]*b[1] - J[1, 2]*b[2])/det, (-J[2, 1]*b[1] + J[1, 1]*b[2])/det};
  q := [qq[1], dq[1], ddq[1], dddq[1]; qq[2], dq[2], ddq[2], dddq[2]];
end jointDerivatives;
