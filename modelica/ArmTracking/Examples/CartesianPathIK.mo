within ArmTracking.Examples;
model CartesianPathIK
  "Cartesian pick-and-place path through inverse kinematics; forward kinematics of the joint references must reproduce the path (x_err = y_err = 0)"
  Sources.CartesianPath path "Path A -> B -> A with the Table 2.1 link lengths";
  output Real x(unit="m") "Path x";
  output Real y(unit="m") "Path y";
  output Real q1(unit="rad") "Joint reference 1";
  output Real q2(unit="rad") "Joint reference 2";
  output Real x_err(unit="m") "Forward kinematics of (q1, q2) minus path x";
  output Real y_err(unit="m") "Forward kinematics of (q1, q2) minus path y";
  output Real qm1(unit="rad") "Shoulder motor reference";
  output Real dqm1(unit="rad/s") "Its derivative";
  Real p[2] "Forward kinematics of the joint references";
equation
  p = Functions.forwardKinematics(path.q1, path.q2, path.a1, path.a2);
  x = path.x;
  y = path.y;
  q1 = path.q1;
  q2 = path.q2;
  x_err = p[1] - path.x;
  y_err = p[2] - path.y;
  qm1 = path.qm1;
  dqm1 = path.dqm1;
  annotation(experiment(StopTime=10, Interval=1e-3));
end CartesianPathIK;
