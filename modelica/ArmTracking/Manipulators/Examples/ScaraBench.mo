within ArmTracking.Manipulators.Examples;
model ScaraBench
  "SCARA test bench: the functions of the model evaluated at the input state (q, qd, qdd) and the robot moving freely from q_start with the same parameters (the quill falls, the arms spin down)"
  extends ArmTracking.Manipulators.Examples.BenchInterface(n=4);
  Robots.Scara robot(coulomb=false, q_start={0.3, -0.5, 0.05, 0.2}, qd_start={1.5, -2, 0, 3})
    "Robot (parameters of the functions below); no joint torques (its motion without Coulomb friction, a stick-slip problem at rest; the functions get Tc)";
equation
  robot.tau = zeros(n);
  q_swing = robot.q;
  tau = Functions.rne(robot.dh, robot.sigma, robot.m, robot.r, robot.I, robot.Jm, robot.G, robot.B,
    robot.Tc, robot.gravity, q, qd, qdd);
  M = Functions.inertiaMatrix(robot.dh, robot.sigma, robot.m, robot.r, robot.I, robot.Jm, robot.G, q);
  tau_g = Functions.gravityLoad(robot.dh, robot.sigma, robot.m, robot.r, robot.gravity, q);
  T = Functions.forwardKinematics(robot.dh, robot.sigma, q);
  annotation(experiment(StopTime=1, Interval=1e-3, Tolerance=1e-8));
end ScaraBench;
