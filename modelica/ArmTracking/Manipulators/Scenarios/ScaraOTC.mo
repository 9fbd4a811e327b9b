within ArmTracking.Manipulators.Scenarios;
model ScaraOTC
  "Joint-space pick-and-place of the Scara under CTC + FFC with the online torque compensator (section 4.4.1 for n joints): a perceptron n-(n+1)-n, input the joint coordinates, trained to make the PD + feed-forward voltages vanish, output added to the computed torque (see the package documentation)"
  extends PartialScaraCTCFFC;
  parameter Integer nn_learningMode = 1 "Network learning mode: 1 thesis (Appendix D: reset + N iterations at every evaluation), 2 online (weights persist, one step every nn_Ts) [1]";
  parameter Integer nn_N = 39 "Thesis mode: backpropagation iterations per evaluation (Appendix D: 39) [1]";
  parameter Real nn_alpha(unit="1") = 0.005 "Learning rate (thesis: 0.1, which with N = 39-40 steps makes the network a gain that destabilises the PUMA 560: see the package documentation)";
  parameter Units.Time nn_Ts = 0.02 "Online mode: sample period of the weight updates";
  parameter Integer nn_nHidden = n + 1 "Hidden neurons (the thesis's 2-joint network: 3 = n + 1)";
  parameter Integer nn_seed = 123456789 "Seed of the hidden layer's pseudo-random starting weights (Controllers.PerceptronNLearning)";
  parameter Real nn_scale(unit="1") = 0.5 "Half-width of the hidden layer's starting weights and biases";
  Controllers.PerceptronNLearning nn(nIn=n, nOut=n, nHidden=nn_nHidden, learningMode=nn_learningMode, N=nn_N,
    alpha=nn_alpha, Ts=nn_Ts, seed=nn_seed, scale=nn_scale)
    "OTC network: x = joint coordinates, e = PD + FFC voltages, y = joint torques added to the computed torque";
  output Real nn_y[n] "Network torques (forces) added at the joints";
  output Real nn_E(unit="V2") "Performance index sum of (u_pd + u_ff)^2";
equation
  nn.x = robot.q;
  nn.e = pd.tau + ffc.v;
  tau_nn = nn.y;
  nn_y = nn.y;
  nn_E = nn.E;
  annotation(experiment(StopTime=5, Interval=1e-3, Tolerance=1e-7));
end ScaraOTC;
