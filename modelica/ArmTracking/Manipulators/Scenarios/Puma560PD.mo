within ArmTracking.Manipulators.Scenarios;
model Puma560PD
  "Joint-space pick-and-place of the Puma560 under PD per joint (see the package documentation)"
  parameter Integer n = 6 "Number of joints";
  parameter Real ref_offset[n] = {0, 0.7853981633974483, -3.141592653589793, 0, 0.7853981633974483, 0} "First hold level per joint (rad; m for a prismatic joint)";
  parameter Real ref_amplitude[n] = {0.8, -0.4, 0.6, 0.5, -0.5, 0.8} "Move per joint (rad or m)";
  parameter Units.Time ref_holdTime = 1 "Duration of each hold";
  parameter Units.Time ref_moveTime = 1.5 "Duration of each move";
  parameter Units.Time ref_blendTime = 0.3 "Blend at each end of a move";
  parameter Real dist_tau[n] = {0, 0, 0, 0, 0, 0} "Disturbance torque (force) step on every joint, added to the controller's (unstructured case)";
  parameter Units.Time dist_startTime = 3 "Time of the disturbance step";
  parameter Real pd_Kp[n] = {1463.8, 1765.5, 375.14, 77.013, 68.539, 77.642} "PD proportional gains (J_j wn^2, wn = 20 rad/s)";
  parameter Real pd_Kd[n] = {146.38, 176.55, 37.514, 7.7013, 6.8539, 7.7642} "PD derivative gains (2 zeta wn J_j, zeta = 1)";
  Robots.Puma560 robot(Tc=zeros(n, 2), q_start=ref_offset) "Plant, Coulomb friction off, at rest on the first hold level";
  Sources.JointPickAndPlace ref(n=n, offset=ref_offset, amplitude=ref_amplitude, holdTime=ref_holdTime,
    moveTime=ref_moveTime, blendTime=ref_blendTime) "Reference of every joint";
  Controllers.JointPD pd(n=n, Kp=pd_Kp, Kd=pd_Kd) "PD per joint";
  output Real q[n] "Joint coordinates";
  output Real q_ref[n] "Reference joint coordinates";
  output Real e[n] "Tracking errors q_ref - q";
  output Real tau[n] "Joint torques (forces) of the controller";
  output Real tau_d[n] "Disturbance torques (forces) on the joints";
  output Real p_ee[3](each unit="m") "End-effector position";
equation
  connect(ref.q, pd.q_ref);
  connect(ref.qd, pd.qd_ref);
  connect(robot.q, pd.q);
  connect(robot.qd, pd.qd);
  q = robot.q;
  q_ref = ref.q;
  e = q_ref - q;
  tau_d = if time >= dist_startTime then dist_tau else zeros(n);
  robot.tau = pd.tau + tau_d;
  tau = pd.tau;
  p_ee = robot.p_ee;
  annotation(experiment(StopTime=5, Interval=1e-3, Tolerance=1e-7));
end Puma560PD;
