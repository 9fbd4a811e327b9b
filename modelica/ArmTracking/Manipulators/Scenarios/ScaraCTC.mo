within ArmTracking.Manipulators.Scenarios;
model ScaraCTC
  "Joint-space pick-and-place of the Scara under computed torque (see the package documentation)"
  parameter Integer n = 4 "Number of joints";
  parameter Real ref_offset[n] = {0, 0, 0.05, 0} "First hold level per joint (rad; m for a prismatic joint)";
  parameter Real ref_amplitude[n] = {1.0, -1.2, 0.1, 1.5} "Move per joint (rad or m)";
  parameter Units.Time ref_holdTime = 1 "Duration of each hold";
  parameter Units.Time ref_moveTime = 1.5 "Duration of each move";
  parameter Units.Time ref_blendTime = 0.3 "Blend at each end of a move";
  parameter Real dist_tau[n] = {0, 0, 0, 0} "Disturbance torque (force) step on every joint, added to the controller's (unstructured case)";
  parameter Units.Time dist_startTime = 3 "Time of the disturbance step";
  parameter Units.AngularVelocity ctc_wn = 20 "Outer-loop natural frequency";
  parameter Real ctc_zeta = 1 "Outer-loop damping ratio";
  parameter Real plant_mass_ratio = 1 "Plant's link masses over the nominal ones the controller keeps (1: exact copy; the structured case of Table 3.1 sets 1.2/0.93)";
  parameter Real plant_length_ratio = 1 "Plant's lengths (DH d and a, centres of mass) over the nominal ones the controller keeps (the structured case of Table 3.1 sets 0.30/0.15)";
  Robots.Scara robot(Tc=zeros(n, 2), q_start=ref_offset, massScale=plant_mass_ratio, lengthScale=plant_length_ratio)
    "Plant, Coulomb friction off, at rest on the first hold level, masses and lengths times plant_mass_ratio and plant_length_ratio";
  Sources.JointPickAndPlace ref(n=n, offset=ref_offset, amplitude=ref_amplitude, holdTime=ref_holdTime,
    moveTime=ref_moveTime, blendTime=ref_blendTime) "Reference of every joint";
  Controllers.ComputedTorque ctc(n=n, Kp=fill(ctc_wn^2, n), Kd=fill(2*ctc_zeta*ctc_wn, n), dh=robot.dh,
    sigma=robot.sigma, m=robot.m, r=robot.r, I=robot.I, Jm=robot.Jm, G=robot.G, B=robot.B,
    Tc=robot.Tc, gravity=robot.gravity) "Computed torque with the nominal parameters (the plant's unless plant_mass_ratio or plant_length_ratio differ from 1)";
  output Real q[n] "Joint coordinates";
  output Real q_ref[n] "Reference joint coordinates";
  output Real e[n] "Tracking errors q_ref - q";
  output Real tau[n] "Joint torques (forces) of the controller";
  output Real tau_d[n] "Disturbance torques (forces) on the joints";
  output Real p_ee[3](each unit="m") "End-effector position";
equation
  connect(ref.q, ctc.q_ref);
  connect(ref.qd, ctc.qd_ref);
  connect(ref.qdd, ctc.qdd_ref);
  connect(robot.q, ctc.q);
  connect(robot.qd, ctc.qd);
  q = robot.q;
  q_ref = ref.q;
  e = q_ref - q;
  tau_d = if time >= dist_startTime then dist_tau else zeros(n);
  robot.tau = ctc.tau + tau_d;
  tau = ctc.tau;
  p_ee = robot.p_ee;
  annotation(experiment(StopTime=5, Interval=1e-3, Tolerance=1e-7));
end ScaraCTC;
