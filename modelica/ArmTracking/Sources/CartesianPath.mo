within ArmTracking.Sources;
block CartesianPath
  "End-effector pick-and-place between points A and B (straight line, C3 timing law of Functions.pickAndPlace) mapped to joint and motor-angle references through inverse kinematics 2.4-2.5"
  parameter Units.Length a1 = 0.25 "Link 1 length used by the inverse kinematics";
  parameter Units.Length a2 = 0.15 "Link 2 length used by the inverse kinematics";
  parameter Units.GearRatio r1 = 90 "Shoulder gear ratio (motor reference = r1*q1)";
  parameter Units.GearRatio r2 = 220 "Elbow gear ratio (motor reference = r2*q2)";
  parameter Units.Position xA = 0.30 "x of the 'place' point A";
  parameter Units.Position yA = 0.10 "y of the 'place' point A";
  parameter Units.Position xB = 0.15 "x of the 'pick' point B";
  parameter Units.Position yB = 0.30 "y of the 'pick' point B";
  parameter Units.Time startTime = 0 "Start of the periodic pattern";
  parameter Units.Time holdTime = 1 "Hold duration at A and at B";
  parameter Units.Time moveTime = 1.5 "Duration of each move A->B and B->A";
  parameter Units.Time blendTime = 0.3 "Blend duration at each end of a move";
  Interfaces.RealOutput x(unit="m") "Reference end-effector x";
  Interfaces.RealOutput y(unit="m") "Reference end-effector y";
  Interfaces.RealOutput q1(unit="rad") "Reference shoulder angle (eq 2.5, atan2 form)";
  Interfaces.RealOutput q2(unit="rad") "Reference elbow angle (eq 2.4, q2 >= 0)";
  Interfaces.RealOutput qm1(unit="rad") "Reference shoulder motor angle r1*q1";
  Interfaces.RealOutput dqm1(unit="rad/s") "1st derivative of qm1";
  Interfaces.RealOutput d2qm1(unit="rad/s2") "2nd derivative of qm1";
  Interfaces.RealOutput d3qm1(unit="rad/s3") "3rd derivative of qm1";
  Interfaces.RealOutput qm2(unit="rad") "Reference elbow motor angle r2*q2";
  Interfaces.RealOutput dqm2(unit="rad/s") "1st derivative of qm2";
  Interfaces.RealOutput d2qm2(unit="rad/s2") "2nd derivative of qm2";
  Interfaces.RealOutput d3qm2(unit="rad/s3") "3rd derivative of qm2";
  Real s[4] "Path parameter in [0,1] and its derivatives";
  Real p[2, 4] "Path and derivatives";
  Real qq[2, 4] "Joint angles and derivatives";
equation
  // The path must stay away from the singular configurations q2 = 0 and q2 = pi (det J = a1 a2 sin q2).
  s = Functions.pickAndPlace(time, 0, 1, startTime, holdTime, moveTime, blendTime);
  p = [xA + (xB - xA)*s[1], (xB - xA)*s[2], (xB - xA)*s[3], (xB - xA)*s[4];
       yA + (yB - yA)*s[1], (yB - yA)*s[2], (yB - yA)*s[3], (yB - yA)*s[4]];
  qq = Functions.jointDerivatives(p, a1, a2);
  x = p[1, 1];
  y = p[2, 1];
  q1 = qq[1, 1];
  q2 = qq[2, 1];
  qm1 = r1*qq[1, 1];
  dqm1 = r1*qq[1, 2];
  d2qm1 = r1*qq[1, 3];
  d3qm1 = r1*qq[1, 4];
  qm2 = r2*qq[2, 1];
  dqm2 = r2*qq[2, 2];
  d2qm2 = r2*qq[2, 3];
  d3qm2 = r2*qq[2, 4];
end CartesianPath;
