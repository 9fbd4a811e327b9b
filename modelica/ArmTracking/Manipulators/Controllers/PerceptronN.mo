within ArmTracking.Manipulators.Controllers;
block PerceptronN
  "Two-layer perceptron nIn-nHidden-nOut in the thesis's learning mode (Appendix D: weights reset at every evaluation, N iterations on the present teaching signal), sizes from parameters: the n-joint form of ArmTracking.Neural.PerceptronThesis"
  parameter Integer nIn(min=1) "Number of inputs (OTC: the joint coordinates; FEL: the desired joint coordinates)";
  parameter Integer nOut(min=1) "Number of outputs (one per joint)";
  parameter Integer nHidden(min=1) = 3 "Number of hidden neurons (the thesis's 2-DOF network: 3)";
  parameter Integer N = 39 "Iterations per evaluation (Appendix D: 39 OTC, 40 FEL) [1]";
  parameter Real alpha(unit="1") = 0.1 "Learning rate (thesis: 0.1)";
  parameter Real W1_start(unit="1") = 0.5 "Initial value of every hidden-layer weight (Appendix D), unless W1_0 is given";
  parameter Real b1_start(unit="1") = -0.3 "Initial value of every hidden-layer bias (Appendix D), unless b1_0 is given";
  parameter Real W2_start(unit="1") = 0.2 "Initial value of every output-layer weight (Appendix D), unless W2_0 is given";
  parameter Real b2_start(unit="1") = -1 "Initial value of every output-layer bias (Appendix D), unless b2_0 is given";
  parameter Real W1_0[nHidden, nIn] = fill(W1_start, nHidden, nIn) "Initial hidden-layer weights";
  parameter Real b1_0[nHidden] = fill(b1_start, nHidden) "Initial hidden-layer biases";
  parameter Real W2_0[nOut, nHidden] = fill(W2_start, nOut, nHidden) "Initial output-layer weights";
  parameter Real b2_0[nOut] = fill(b2_start, nOut) "Initial output-layer biases";
  ArmTracking.Interfaces.RealInput x[nIn] "Network input";
  ArmTracking.Interfaces.RealInput e[nOut] "Teaching signal, target minus output";
  ArmTracking.Interfaces.RealOutput y[nOut] "Network output";
  ArmTracking.Interfaces.RealOutput E "Performance index e'e (eq 4.4)";
equation
  y = Functions.perceptronThesisOutput(x, e, alpha, N, W1_0, b1_0, W2_0, b2_0);
  E = e*e;
end PerceptronN;
