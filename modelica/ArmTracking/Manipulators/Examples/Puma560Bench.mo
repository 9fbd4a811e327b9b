within ArmTracking.Manipulators.Examples;
model Puma560Bench
  "PUMA 560 test bench: the functions of the model evaluated at the input state (q, qd, qdd) and the robot swinging freely from q_start with the same parameters"
  extends ArmTracking.Manipulators.Examples.BenchInterface(n=6);
  Robots.Puma560 robot(coulomb=false, q_start={0, 0.7853981633974483, -3.141592653589793, 0, 0.7853981633974483, 0})
    "Robot (parameters of the functions below); no joint torques: it swings from the toolbox's pose qn (its motion without Coulomb friction, a stick-slip problem at rest; the functions get Tc)";
equation
  robot.tau = zeros(n);
  q_swing = robot.q;
  tau = Functions.rne(robot.dh, robot.sigma, robot.m, robot.r, robot.I, robot.Jm, robot.G, robot.B,
    robot.Tc, robot.gravity, q, qd, qdd);
  M = Functions.inertiaMatrix(robot.dh, robot.sigma, robot.m, robot.r, robot.I, robot.Jm, robot.G, q);
  tau_g = Functions.gravityLoad(robot.dh, robot.sigma, robot.m, robot.r, robot.gravity, q);
  T = Functions.forwardKinematics(robot.dh, robot.sigma, q);
  annotation(experiment(StopTime=1, Interval=1e-3, Tolerance=1e-8));
end Puma560Bench;
