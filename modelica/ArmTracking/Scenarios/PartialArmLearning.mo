within ArmTracking.Scenarios;
partial model PartialArmLearning
  "Table 3.1 plant, switched pick-and-place, disturbance and tracking errors: the base of the learning scenarios"
  // the plant defaults to Table 3.1's 'accurate' values (structured uncertainty), as ArmFEL/ArmOTC
  extends PartialArmPlant(plant_R=4, plant_L=2.4e-3, plant_K=0.053, plant_Jm=4.2e-6, plant_Bm=1e-3,
    plant_a1=0.35, plant_a2=0.30, plant_m1=2.3, plant_m2=1.2);
  parameter Units.Angle ref_offset = 0 "Pick-and-place reference: lower motor-angle level";
  parameter Units.Angle ref_amplitude = 10 "Pick-and-place reference: upper minus lower level (motor angle)";
  parameter Units.Time ref_startTime = 0 "Pick-and-place reference: start of the pattern";
  parameter Units.Time ref_holdTime = 1 "Pick-and-place reference: hold duration";
  parameter Units.Time ref_moveTime = 1.5 "Pick-and-place reference: move duration";
  parameter Units.Time ref_blendTime = 0.3 "Pick-and-place reference: blend duration at each end of a move";
  parameter Units.Time ref_switchTime = 1e10 "Generalisation (issue 11 point 6): time from which the second pattern is followed (default never; 100 = after the 20 periods, 0 = a fresh start on it)";
  parameter Units.Angle ref_amplitude2 = 14 "Second pattern: upper minus lower level (motor angle)";
  parameter Units.Time ref_holdTime2 = 0.8 "Second pattern: hold duration";
  parameter Units.Time ref_moveTime2 = 1.2 "Second pattern: move duration (cruise 15.6 rad/s against the first's 8.33)";
  parameter Units.Time ref_blendTime2 = 0.3 "Second pattern: blend duration";
  parameter Units.Torque dist_tau1 = 2 "Disturbance torque added to joint 1's load from dist_startTime (section 4.4.1: 2; 0 = no disturbance)";
  parameter Units.Torque dist_tau2 = 2 "Disturbance torque added to joint 2's load from dist_startTime (section 4.4.1: 2; 0 = no disturbance)";
  parameter Units.Time dist_startTime = 5 "Time at which the disturbance torques are switched on";
  Sources.DisturbanceStep distStep1(tau_d=dist_tau1, startTime=dist_startTime) "Joint 1 disturbance torque";
  Sources.DisturbanceStep distStep2(tau_d=dist_tau2, startTime=dist_startTime) "Joint 2 disturbance torque";
  Components.Disturbance dist1 "Adds the disturbance to joint 1's load";
  Components.Disturbance dist2 "Adds the disturbance to joint 2's load";
  Sources.PickAndPlaceSwitched ref(offset=ref_offset, amplitude=ref_amplitude, startTime=ref_startTime,
    holdTime=ref_holdTime, moveTime=ref_moveTime, blendTime=ref_blendTime, switchTime=ref_switchTime,
    amplitude2=ref_amplitude2, holdTime2=ref_holdTime2, moveTime2=ref_moveTime2, blendTime2=ref_blendTime2)
    "Pick-and-place reference, fed to both motors as in the thesis; a second pattern from ref_switchTime";
  output Real tau_d1(unit="N.m") "Disturbance torque on joint 1";
  output Real tau_d2(unit="N.m") "Disturbance torque on joint 2";
  Real e1(unit="rad") "Shoulder motor tracking error qm1_ref - qm1";
  Real e2(unit="rad") "Elbow motor tracking error qm2_ref - qm2";
  Real de1(unit="rad/s") "Its time derivative";
  Real de2(unit="rad/s") "Its time derivative";
equation
  connect(distStep1.tau, dist1.tau_d);
  connect(distStep2.tau, dist2.tau_d);
  connect(dist1.flange, arm.flange_1);
  connect(dist2.flange, arm.flange_2);
  qm1_ref = ref.y;
  qm2_ref = ref.y;
  e1 = ref.y - motor1.theta_m;
  e2 = ref.y - motor2.theta_m;
  de1 = ref.dy - motor1.w_m;
  de2 = ref.dy - motor2.w_m;
  tau_d1 = dist1.tau_d;
  tau_d2 = dist2.tau_d;
  annotation(Documentation(info="<html><p>The part every learning-controller scenario shares (PartialArmFEL and
PartialArmOTC with their steepest-descent and Levenberg-Marquardt networks, ArmRCT, ArmNNLewis): the plant of PartialArmPlant with Table
3.1's 'accurate' values, a pick-and-place reference that switches to a second, unseen pattern at
<code>ref_switchTime</code> (the generalisation study), the disturbance torques from
<code>dist_startTime</code>, and the motor tracking errors and their rates. With the default <code>ref_switchTime</code> (never) the reference is
the first pattern alone, as Sources.PickAndPlace gives it. The extending model
sets the motor voltages <code>motor1.v</code>, <code>motor2.v</code> and the outputs
<code>u_pd1</code>, <code>u_pd2</code>.</p></html>"));
end PartialArmLearning;
