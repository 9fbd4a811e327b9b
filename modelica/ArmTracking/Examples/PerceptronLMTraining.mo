within ArmTracking.Examples;
model PerceptronLMTraining
  "Levenberg-Marquardt perceptrons fed with known time functions as input and teaching signal: the online weights and damping after k trials and the thesis-mode output are compared with an independent NumPy implementation"
  parameter Real Ts(unit="s") = 0.1 "Sample period of the weight updates";
  parameter Real mu0(unit="1") = 0.01 "Initial damping of the online network";
  parameter Real muMin(unit="1") = 1e-4 "Lower bound of the online network's damping";
  parameter Integer N = 8 "Levenberg-Marquardt trials of the thesis-mode network [1]";
  parameter Real mu0Thesis(unit="1") = 1e-4 "Damping of the thesis-mode network's first trial";
  Neural.PerceptronLMOnline nn(Ts=Ts, mu0=mu0, muMin=muMin) "Online network under test";
  Neural.PerceptronLMThesis nnThesis(N=N, mu0=mu0Thesis) "Thesis-mode network on the same signals";
  output Real x1 "Network input 1";
  output Real x2 "Network input 2";
  output Real e1 "Teaching signal 1";
  output Real e2 "Teaching signal 2";
  output Real W1[3, 2] "Online hidden-layer weights";
  output Real b1[3] "Online hidden-layer biases";
  output Real W2[2, 3] "Online output-layer weights";
  output Real b2[2] "Online output-layer biases";
  output Real mu "Online damping";
  output Real y[2] "Online network output";
  output Real yThesis[2] "Thesis-mode network output";
equation
  // Smooth, non-constant signals, large enough that the thesis-mode trials fail for some
  // times (mu grows, and a success after failures), converge to round-off for others.
  x1 = 3 + time;
  x2 = -1 - time;
  e1 = 50*cos(3*time);
  e2 = -35 + 10*time;
  nn.x = {x1, x2};
  nn.e = {e1, e2};
  nnThesis.x = {x1, x2};
  nnThesis.e = {e1, e2};
  W1 = nn.W1;
  b1 = nn.b1;
  W2 = nn.W2;
  b2 = nn.b2;
  mu = nn.mu;
  y = nn.y;
  yThesis = nnThesis.y;
  annotation(experiment(StopTime=0.55, Interval=0.05, Tolerance=1e-8));
end PerceptronLMTraining;
