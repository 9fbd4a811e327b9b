within ArmTracking.Scenarios;
model ArmOTCOnline
  "Scenario arm_otc_online: ArmOTC with the online learning mode"
  // The network's torque acts on the motor rotor, where the PD output answers 1 N.m with about
  // -R/Km = -75 V: alpha must be about 75 times smaller than in FEL for the same per-sample loop
  // gain (alpha = 0.1 diverges at once).
  extends ArmOTC(nn_learningMode=2, nn_alpha=0.002, nn_Ts=0.02);
  annotation(experiment(StopTime=10, Interval=1e-3, Tolerance=1e-6),
    Documentation(info="<html><p>Scenario arm_otc_online: ArmOTC with the online learning mode (weights persist, one backpropagation step every nn_Ts = 20 ms, alpha = 0.002)</p></html>"));
end ArmOTCOnline;
