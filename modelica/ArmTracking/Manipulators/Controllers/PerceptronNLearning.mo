within ArmTracking.Manipulators.Controllers;
block PerceptronNLearning
  "Two-layer perceptron nIn-nHidden-nOut with a learning-mode switch, the n-joint form of ArmTracking.Neural.Perceptron: 1 = thesis mode (PerceptronN), 2 = online mode (PerceptronNOnline); starting weights small and pseudo-random (Functions.uniformWeights) on the hidden layer, zero on the output layer"
  parameter Integer nIn(min=1) "Number of inputs";
  parameter Integer nOut(min=1) "Number of outputs";
  parameter Integer nHidden(min=1) = 3 "Number of hidden neurons";
  parameter Integer learningMode = 1 "1: thesis (weights reset at every evaluation, N iterations on the present error); 2: online (weights persist, one iteration every Ts) [1]";
  parameter Integer N = 39 "Thesis mode: iterations per evaluation (Appendix D: 39 OTC, 40 FEL) [1]";
  parameter Real alpha(unit="1") = 0.1 "Learning rate of both modes (thesis: 0.1)";
  parameter Real Ts(unit="s") = 0.02 "Online mode: sample period of the weight updates";
  parameter Integer seed = 123456789 "Seed of the hidden layer's starting weights, drawn row by row, then its biases (Functions.uniformVector)";
  parameter Real scale(unit="1") = 0.5 "Half-width of the hidden layer's starting weights and biases";
  parameter Real W1_0[nHidden, nIn](each fixed=false) "Initial hidden-layer weights (initial equation: Functions.uniformWeights)";
  parameter Real b1_0[nHidden](each fixed=false) "Initial hidden-layer biases (initial equation: the sequence continued)";
  parameter Real W2_0[nOut, nHidden] = zeros(nOut, nHidden) "Initial output-layer weights (zero: the network adds nothing at the start)";
  parameter Real b2_0[nOut] = zeros(nOut) "Initial output-layer biases";
  ArmTracking.Interfaces.RealInput x[nIn] "Network input";
  ArmTracking.Interfaces.RealInput e[nOut] "Teaching signal, target minus output";
  ArmTracking.Interfaces.RealOutput y[nOut] "Output of the selected network";
  ArmTracking.Interfaces.RealOutput E "Performance index e'e (eq 4.4)";
  PerceptronN thesis(nIn=nIn, nOut=nOut, nHidden=nHidden, N=if learningMode == 1 then N else 0, alpha=alpha,
    W1_0=W1_0, b1_0=b1_0, W2_0=W2_0, b2_0=b2_0) "Thesis-mode network (no iterations in the online mode)";
  PerceptronNOnline online(nIn=nIn, nOut=nOut, nHidden=nHidden, Ts=Ts, t0=if learningMode == 2 then 0 else 1e30,
    alpha=alpha, W1_0=W1_0, b1_0=b1_0, W2_0=W2_0, b2_0=b2_0)
    "Online-mode network (its first sample is put beyond any run in the thesis mode: no events)";
initial equation
  W1_0 = Functions.uniformWeights(nHidden, nIn, seed, scale);
  b1_0 = Functions.uniformVector(nHidden, seed, scale, nHidden*nIn);
equation
  thesis.x = x;
  thesis.e = e;
  online.x = x;
  online.e = e;
  y = if learningMode == 1 then thesis.y else online.y;
  E = e*e;
end PerceptronNLearning;
