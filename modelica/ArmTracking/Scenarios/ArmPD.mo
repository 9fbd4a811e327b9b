within ArmTracking.Scenarios;
model ArmPD
  "Scenario arm_pd (figures 3.5-3.6): the arm driven by two PD-controlled motors"
  extends PartialArmPlant;
  parameter Units.ProportionalGain pd_Kp = 9.42 "PD proportional gain (Appendix B)";
  parameter Units.DerivativeGain pd_Kd = 0.0345 "PD derivative gain (Appendix B)";
  parameter Units.Angle ref_offset = 0 "Pick-and-place reference: lower motor-angle level";
  parameter Units.Angle ref_amplitude = 10 "Pick-and-place reference: upper minus lower level (motor angle)";
  parameter Units.Time ref_startTime = 0 "Pick-and-place reference: start of the pattern";
  parameter Units.Time ref_holdTime = 1 "Pick-and-place reference: hold duration";
  parameter Units.Time ref_moveTime = 1.5 "Pick-and-place reference: move duration";
  parameter Units.Time ref_blendTime = 0.3 "Pick-and-place reference: blend duration at each end of a move";
  Sources.PickAndPlace ref(offset=ref_offset, amplitude=ref_amplitude, startTime=ref_startTime,
    holdTime=ref_holdTime, moveTime=ref_moveTime, blendTime=ref_blendTime)
    "Pick-and-place reference, fed to both motors as in the thesis";
  Controllers.PD pd1(Kp=pd_Kp, Kd=pd_Kd) "Shoulder motor PD";
  Controllers.PD pd2(Kp=pd_Kp, Kd=pd_Kd) "Elbow motor PD";
equation
  connect(ref.y, pd1.ref);
  connect(ref.dy, pd1.dref);
  connect(motor1.theta_m, pd1.theta);
  connect(motor1.w_m, pd1.w);
  connect(ref.y, pd2.ref);
  connect(ref.dy, pd2.dref);
  connect(motor2.theta_m, pd2.theta);
  connect(motor2.w_m, pd2.w);
  qm1_ref = ref.y;
  qm2_ref = ref.y;
  u_pd1 = pd1.u;
  u_pd2 = pd2.u;
  connect(pd1.u, motor1.v);
  connect(pd2.u, motor2.v);
  annotation(experiment(StopTime=10, Interval=1e-3, Tolerance=1e-6),
    Documentation(info="<html><p>Scenario arm_pd (figures 3.5-3.6): the arm driven by two PD-controlled motors following one pick-and-place reference</p></html>"));
end ArmPD;
