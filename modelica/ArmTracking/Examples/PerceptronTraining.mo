within ArmTracking.Examples;
model PerceptronTraining
  "Online perceptron fed with known time functions as input and teaching signal: its weights after k updates are compared with an independent NumPy implementation of eqs 4.12-4.17"
  parameter Real Ts(unit="s") = 0.1 "Sample period of the weight updates";
  parameter Real alpha(unit="1") = 0.1 "Learning rate";
  Neural.PerceptronOnline nn(Ts=Ts, alpha=alpha) "Network under test";
  Neural.PerceptronThesis nnThesis(N=39, alpha=alpha) "Thesis-mode network on the same signals";
  output Real x1 "Network input 1";
  output Real x2 "Network input 2";
  output Real e1 "Teaching signal 1";
  output Real e2 "Teaching signal 2";
  output Real W1[3, 2] "Online hidden-layer weights";
  output Real b1[3] "Online hidden-layer biases";
  output Real W2[2, 3] "Online output-layer weights";
  output Real b2[2] "Online output-layer biases";
  output Real y[2] "Online network output";
  output Real yThesis[2] "Thesis-mode network output";
  output Real E "Performance index e'e";
equation
  // Smooth, non-constant signals, so that every weight and every input/time coupling is exercised.
  x1 = 1 + time;
  x2 = 2 - 3*time;
  e1 = 0.5*cos(time);
  e2 = -0.3 + time;
  nn.x = {x1, x2};
  nn.e = {e1, e2};
  nnThesis.x = {x1, x2};
  nnThesis.e = {e1, e2};
  W1 = nn.W1;
  b1 = nn.b1;
  W2 = nn.W2;
  b2 = nn.b2;
  y = nn.y;
  yThesis = nnThesis.y;
  E = nn.E;
  annotation(experiment(StopTime=0.55, Interval=0.05, Tolerance=1e-8));
end PerceptronTraining;
