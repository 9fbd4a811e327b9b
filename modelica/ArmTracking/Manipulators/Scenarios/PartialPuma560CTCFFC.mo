within ArmTracking.Manipulators.Scenarios;
partial model PartialPuma560CTCFFC
  "PartialPuma560Motors with the computed torque of the links and the motors' feed-forward (eq 3.10); a further joint torque enters through tau_nn: the base of Puma560CTCFFC and Puma560OTC"
  extends PartialPuma560Motors;
  Controllers.ComputedTorque ctc(n=n, Kp=zeros(n), Kd=zeros(n), dh=robot.dh, sigma=robot.sigma, m=robot.m, r=robot.r,
    I=robot.I, Jm=zeros(n), G=robot.G, B=zeros(n), Tc=zeros(n, 2), gravity=robot.gravity)
    "Computed torque of the links alone, rne(q, qd, qdd_ref) with the nominal parameters and without the rotors (the feed-forward drives those)";
  Controllers.MotorFeedForward ffc(n=n, R=mot_R, L=mot_L, K=mot_K, Jm=robot.Jm, B=robot.B, G=robot.G)
    "Feed-forward of the motors with their nominal parameters";
  Real tau_nn[n] "Joint torques (forces) added to the computed torque";
  output Real tau_ctc[n] "Computed torque of the links";
  output Real u_ff[n](each unit="V") "Feed-forward voltages";
equation
  connect(ref.q, ctc.q_ref);
  connect(ref.qd, ctc.qd_ref);
  connect(ref.qdd, ctc.qdd_ref);
  connect(robot.q, ctc.q);
  connect(robot.qd, ctc.qd);
  connect(ref.qd, ffc.qd_ref);
  connect(ref.qdd, ffc.qdd_ref);
  connect(ref.qddd, ffc.qddd_ref);
  v_add = ffc.v;
  tau_add = ctc.tau + tau_nn;
  tau_ctc = ctc.tau;
  u_ff = ffc.v;
end PartialPuma560CTCFFC;
