within ArmTracking.Manipulators.Scenarios;
model ScaraLine
  "Straight Cartesian line of the Scara's end effector under computed torque: the joint reference by inverse kinematics in Modelica (Sources.CartesianLine, position and the rotation about z), the controller an exact copy"
  parameter Integer n = 4 "Number of joints";
  parameter Real line_q_start[n] = {-0.6, 1.2, 0.05, 0} "Joint coordinates at the start of the line";
  parameter Real line_delta[3](each unit="m") = {-0.15, 0.2, -0.1} "Line from the start position to the second hold (base frame)";
  parameter Units.Time ref_holdTime = 1 "Duration of each hold";
  parameter Units.Time ref_moveTime = 1.5 "Duration of each move";
  parameter Units.Time ref_blendTime = 0.3 "Blend at each end of a move";
  parameter Units.AngularVelocity ctc_wn = 20 "Outer-loop natural frequency";
  parameter Real ctc_zeta = 1 "Outer-loop damping ratio";
  Robots.Scara robot(Tc=zeros(n, 2), q_start=line_q_start) "Plant, Coulomb friction off, at rest at the start of the line";
  Sources.CartesianLine ref(n=n, dh=robot.dh, sigma=robot.sigma, mask={1, 1, 1, 0, 0, 1}, q_start=line_q_start,
    delta=line_delta, holdTime=ref_holdTime, moveTime=ref_moveTime, blendTime=ref_blendTime)
    "Line reference, joint coordinates by inverse kinematics";
  Controllers.ComputedTorque ctc(n=n, Kp=fill(ctc_wn^2, n), Kd=fill(2*ctc_zeta*ctc_wn, n), dh=robot.dh,
    sigma=robot.sigma, m=robot.m, r=robot.r, I=robot.I, Jm=robot.Jm, G=robot.G, B=robot.B,
    Tc=robot.Tc, gravity=robot.gravity) "Computed torque with an exact copy of the plant's parameters";
  output Real q[n] "Joint coordinates";
  output Real q_ref[n] "Reference joint coordinates (inverse kinematics)";
  output Real e[n] "Tracking errors q_ref - q";
  output Real tau[n] "Joint torques (forces) of the controller";
  output Real p_ee[3](each unit="m") "End-effector position";
  output Real p_ref[3](each unit="m") "Reference end-effector position on the line";
  output Real e_p[3](each unit="m") "Cartesian error p_ref - p_ee";
equation
  connect(ref.q, ctc.q_ref);
  connect(ref.qd, ctc.qd_ref);
  connect(ref.qdd, ctc.qdd_ref);
  connect(robot.q, ctc.q);
  connect(robot.qd, ctc.qd);
  robot.tau = ctc.tau;
  q = robot.q;
  q_ref = ref.q;
  e = q_ref - q;
  tau = ctc.tau;
  p_ee = robot.p_ee;
  p_ref = ref.p;
  e_p = p_ref - p_ee;
  annotation(experiment(StopTime=5, Interval=1e-3, Tolerance=1e-7));
end ScaraLine;
