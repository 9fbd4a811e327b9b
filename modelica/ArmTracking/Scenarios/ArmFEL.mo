within ArmTracking.Scenarios;
model ArmFEL
  "Scenario arm_fel (section 4.4.2, figures 4.15-4.17): PD + feedback-error-learning network"
  extends PartialArmFEL;
  parameter Integer nn_learningMode = 1 "Network learning mode: 1 thesis (Appendix D: reset + N iterations at every evaluation), 2 online (weights persist, one step every nn_Ts) [1]";
  parameter Integer nn_N = 40 "Thesis mode: backpropagation iterations per evaluation (Appendix D) [1]";
  parameter Real nn_alpha(unit="1") = 0.1 "Learning rate";
  parameter Units.Time nn_Ts = 0.001 "Online mode: sample period of the weight updates";
  Neural.Perceptron nn(learningMode=nn_learningMode, N=nn_N, alpha=nn_alpha, Ts=nn_Ts)
    "FEL network: x = desired motor angles, e = PD outputs, y added to the PD outputs (V)";
equation
  nn.x = {ref.y, ref.y};
  nn.e = {pd1.u, pd2.u};
  nn_y1 = nn.y[1];
  nn_y2 = nn.y[2];
  annotation(experiment(StopTime=10, Interval=1e-3, Tolerance=1e-6),
    Documentation(info="<html><p>Scenario arm_fel (section 4.4.2, figures 4.15-4.17): PD + feedback-error-learning network (inputs: desired motor angles, outputs added to the PD voltages, index: sum of squares of the PD outputs); no computed torque, no feed-forward; default Table 3.1 structured uncertainty and 2 N.m on both joints from 5 s, thesis learning mode</p></html>"));
end ArmFEL;
