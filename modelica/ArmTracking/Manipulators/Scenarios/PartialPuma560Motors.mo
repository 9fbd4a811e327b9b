within ArmTracking.Manipulators.Scenarios;
partial model PartialPuma560Motors
  "The Puma560 driven by DC motors with PD on the motor angles, a pick-and-place reference on every joint and a disturbance step; what the controllers add enters through v_add (volts, at the motors) and tau_add (joint torques): the base of Puma560CTCFFC, Puma560OTC and Puma560FEL"
  parameter Integer n = 6 "Number of joints";
  parameter Real ref_offset[n] = {0, 0.7853981633974483, -3.141592653589793, 0, 0.7853981633974483, 0} "First hold level per joint (rad; m for a prismatic joint)";
  parameter Real ref_amplitude[n] = {0.8, -0.4, 0.6, 0.5, -0.5, 0.8} "Move per joint (rad or m)";
  parameter Units.Time ref_holdTime = 1 "Duration of each hold";
  parameter Units.Time ref_moveTime = 1.5 "Duration of each move";
  parameter Units.Time ref_blendTime = 0.3 "Blend at each end of a move";
  parameter Real dist_tau[n] = {0, 0, 0, 0, 0, 0} "Disturbance torque (force) step on every joint (unstructured case)";
  parameter Units.Time dist_startTime = 3 "Time of the disturbance step";
  parameter Real mot_R[n](each unit="Ohm") = {1.6, 1.6, 1.6, 3.9, 3.9, 3.9} "Armature resistances (assumed values, see the package documentation)";
  parameter Real mot_L[n](each unit="H") = {3.7e-3, 3.7e-3, 3.7e-3, 1.2e-3, 1.2e-3, 1.2e-3} "Armature inductances (assumed)";
  parameter Real mot_K[n](each unit="N.m/A") = {0.26, 0.26, 0.26, 0.09, 0.09, 0.09} "Motor constants Kb = Km (assumed)";
  parameter Real pd_Kp[n] = {12.308, 12.308, 12.308, 14.3, 14.3, 14.3} "PD gains on the motor angles (V/rad): R Jm wn^2/K, wn = 100 rad/s";
  parameter Real pd_Kd[n] = {0, 0, 0, 0.19292, 0.19242, 0.19441} "PD derivative gains (V.s/rad): max(0, (2 zeta wn Jm - B - K^2/R) R/K), zeta = 1";
  parameter Real plant_mass_ratio = 1 "Plant's link masses over the controllers' (structured case: 1.2/0.93)";
  parameter Real plant_length_ratio = 1 "Plant's lengths over the controllers' (structured case: 0.30/0.15)";
  parameter Real plant_R_ratio = 1 "Plant's armature resistances over the feed-forward's (structured case: 4/3.5)";
  parameter Real plant_L_ratio = 1 "Plant's armature inductances over the feed-forward's (structured case: 2.4/1.3)";
  parameter Real plant_K_ratio = 1 "Plant's motor constants over the feed-forward's (structured case: 0.053/0.047)";
  parameter Real plant_Jm_ratio = 1 "Plant's rotor inertias over the feed-forward's (structured case: 4.2/3.3)";
  parameter Real plant_B_ratio = 1 "Plant's rotor viscous friction over the feed-forward's (structured case: 1e-3/1e-4)";
  Robots.Puma560 robot(Tc=zeros(n, 2), q_start=ref_offset, massScale=plant_mass_ratio, lengthScale=plant_length_ratio,
    motorInertiaScale=plant_Jm_ratio, motorDampingScale=plant_B_ratio)
    "Plant (rotors included), Coulomb friction off, at rest on the first hold level";
  Components.JointMotors motors(n=n, R=plant_R_ratio*mot_R, L=plant_L_ratio*mot_L, K=plant_K_ratio*mot_K, G=robot.G)
    "Armature circuits of the joint motors";
  Sources.JointPickAndPlace ref(n=n, offset=ref_offset, amplitude=ref_amplitude, holdTime=ref_holdTime,
    moveTime=ref_moveTime, blendTime=ref_blendTime) "Reference of every joint";
  Controllers.JointPD pd(n=n, Kp=pd_Kp .* robot.G, Kd=pd_Kd .* robot.G)
    "PD on the motor angles G q, output in volts (motor gains times G per joint angle)";
  Real v_add[n](each unit="V") "Voltages the controllers add to the PD outputs";
  Real tau_add[n] "Torques (forces) the controllers add at the joints";
  output Real q[n] "Joint coordinates";
  output Real q_ref[n] "Reference joint coordinates";
  output Real e[n] "Tracking errors q_ref - q";
  output Real tau[n] "Joint torques (forces) of the drives: motors plus the controllers' joint torques";
  output Real tau_d[n] "Disturbance torques (forces) on the joints";
  output Real v[n](each unit="V") "Motor voltages";
  output Real u_pd[n](each unit="V") "PD outputs";
  output Real i_a[n](each unit="A") "Armature currents";
  output Real p_ee[3](each unit="m") "End-effector position";
equation
  connect(ref.q, pd.q_ref);
  connect(ref.qd, pd.qd_ref);
  connect(robot.q, pd.q);
  connect(robot.qd, pd.qd);
  connect(robot.qd, motors.qd);
  motors.v = pd.tau + v_add;
  tau_d = if time >= dist_startTime then dist_tau else zeros(n);
  robot.tau = motors.tau + tau_add + tau_d;
  q = robot.q;
  q_ref = ref.q;
  e = q_ref - q;
  tau = motors.tau + tau_add;
  v = motors.v;
  u_pd = pd.tau;
  i_a = motors.i;
  p_ee = robot.p_ee;
end PartialPuma560Motors;
