within ArmTracking.Scenarios;
model ArmFELLM
  "Studies arm_fel_lm*: ArmFEL with its network trained by Levenberg-Marquardt"
  extends PartialArmFEL;
  parameter Boolean nn_online = false "false: thesis mode (reset + nn_N trials at every evaluation); true: online mode (weights persist, one trial every nn_Ts)";
  parameter Integer nn_N = 40 "Thesis mode: Levenberg-Marquardt trials per evaluation (as Appendix D's steepest-descent iterations) [1]";
  parameter Units.Time nn_Ts = 0.02 "Online mode: sample period of the weight updates (as arm_fel_online)";
  parameter Real nn_mu0Thesis(unit="1") = 0.01 "Thesis mode: damping of the first trial of every evaluation";
  parameter Real nn_muMinOnline(unit="1") = 10 "Online mode: initial value and lower bound of the damping";
  parameter Real nn_beta(unit="1") = 10 "Factor of the damping adaptation";
  Neural.PerceptronLM nn(online=nn_online, N=nn_N, Ts=nn_Ts, mu0Thesis=nn_mu0Thesis,
    muMinOnline=nn_muMinOnline, beta=nn_beta)
    "FEL network: x = desired motor angles, e = PD outputs, y added to the PD outputs (V)";
equation
  nn.x = {ref.y, ref.y};
  nn.e = {pd1.u, pd2.u};
  nn_y1 = nn.y[1];
  nn_y2 = nn.y[2];
  annotation(experiment(StopTime=10, Interval=1e-3, Tolerance=1e-6),
    Documentation(info="<html><p>Studies arm_fel_lm and arm_fel_lm_online (issue 11): ArmFEL with its network trained by Levenberg-Marquardt instead of steepest descent (chapter 5's future work), thesis mode by default, online mode with nn_online = true</p></html>"));
end ArmFELLM;
