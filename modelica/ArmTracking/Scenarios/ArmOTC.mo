within ArmTracking.Scenarios;
model ArmOTC
  "Scenario arm_otc (section 4.4.1, figures 4.7-4.14): CTC + FFC + online torque compensator"
  extends PartialArmOTC;
  parameter Integer nn_learningMode = 1 "Network learning mode: 1 thesis (Appendix D: reset + N iterations at every evaluation), 2 online (weights persist, one step every nn_Ts) [1]";
  parameter Integer nn_N = 39 "Thesis mode: backpropagation iterations per evaluation (Appendix D) [1]";
  parameter Real nn_alpha(unit="1") = 0.1 "Learning rate";
  parameter Units.Time nn_Ts = 0.001 "Online mode: sample period of the weight updates";
  Neural.Perceptron nn(learningMode=nn_learningMode, N=nn_N, alpha=nn_alpha, Ts=nn_Ts)
    "OTC network: x = joint angles, e = PD + FFC outputs, y = motor-side torques added to the computed torques";
equation
  nn.x = {arm.q1, arm.q2};
  nn.e = {pd1.u + ffc1.u, pd2.u + ffc2.u};
  nn_y1 = nn.y[1];
  nn_y2 = nn.y[2];
  annotation(experiment(StopTime=10, Interval=1e-3, Tolerance=1e-6),
    Documentation(info="<html><p>Scenario arm_otc (section 4.4.1, figures 4.7-4.14): PD + computed torque + feed-forward + online torque compensator (inputs: joint angles, outputs added to the computed torques on the motor rotors, index: sum of squares of PD + FFC outputs); default Table 3.1 structured uncertainty and 2 N.m on both joints from 5 s, thesis learning mode</p></html>"));
end ArmOTC;
