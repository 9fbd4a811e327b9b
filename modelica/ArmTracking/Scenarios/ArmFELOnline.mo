within ArmTracking.Scenarios;
model ArmFELOnline
  "Scenario arm_fel_online: ArmFEL with the online learning mode"
  // alpha 0.1 (the thesis's) with persistent weights diverges within 3 s: each step changes the
  // output by about 2 alpha (1 + |a1|^2) e and the PD output answers one volt of network output
  // with -1 V, so the per-sample loop gain must stay well below 2 as W2 grows; 20 ms lets the PD
  // loop (time constant about 6 ms) settle between updates.
  extends ArmFEL(nn_learningMode=2, nn_alpha=0.02, nn_Ts=0.02);
  annotation(experiment(StopTime=10, Interval=1e-3, Tolerance=1e-6),
    Documentation(info="<html><p>Scenario arm_fel_online: ArmFEL with the online learning mode (weights persist, one backpropagation step every nn_Ts = 20 ms, alpha = 0.02)</p></html>"));
end ArmFELOnline;
