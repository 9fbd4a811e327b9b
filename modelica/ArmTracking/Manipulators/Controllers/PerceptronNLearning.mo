within ArmTracking.Manipulators.Controllers;
block PerceptronNLearning
  "Two-layer perceptron nIn-nHidden-nOut with a learning-mode switch, the n-joint form of ArmTracking.Neural.Perceptron: 1 = thesis mode (Appendix D: weights reset at every evaluation, N steps on the present teaching signal, as PerceptronN), 2 = online mode (the weights are discrete states that persist, one steepest-descent step every Ts); the hidden layer starts from small pseudo-random values (Functions.uniformWeights), the output layer from zero"
  parameter Integer nIn(min=1) "Number of inputs";
  parameter Integer nOut(min=1) "Number of outputs";
  parameter Integer nHidden(min=1) = 3 "Number of hidden neurons";
  parameter Integer learningMode = 1 "1: thesis (weights reset at every evaluation, N iterations on the present error); 2: online (weights persist, one iteration every Ts) [1]";
  parameter Integer N = 39 "Thesis mode: iterations per evaluation (Appendix D: 39 OTC, 40 FEL) [1]";
  parameter Real alpha(unit="1") = 0.1 "Learning rate of both modes (thesis: 0.1)";
  parameter Real Ts(unit="s") = 0.02 "Online mode: sample period of the weight updates (the first at t = 0)";
  parameter Integer seed = 123456789 "Seed of the hidden layer's starting weights, drawn row by row, then its biases (Functions.uniformVector)";
  parameter Real scale(unit="1") = 0.5 "Half-width of the hidden layer's starting weights and biases";
  parameter Real W1_0[nHidden, nIn](each fixed=false) "Initial hidden-layer weights (initial equation: Functions.uniformWeights)";
  parameter Real b1_0[nHidden](each fixed=false) "Initial hidden-layer biases (initial equation: the sequence continued)";
  parameter Real W2_0[nOut, nHidden] = zeros(nOut, nHidden) "Initial output-layer weights (zero: the network adds nothing at the start)";
  parameter Real b2_0[nOut] = zeros(nOut) "Initial output-layer biases";
  ArmTracking.Interfaces.RealInput x[nIn] "Network input";
  ArmTracking.Interfaces.RealInput e[nOut] "Teaching signal, target minus output";
  ArmTracking.Interfaces.RealOutput y[nOut] "Network output of the selected mode";
  ArmTracking.Interfaces.RealOutput E "Performance index e'e (eq 4.4)";
  Real W1[nHidden, nIn] "Online mode: hidden-layer weights (discrete states)";
  Real b1[nHidden] "Online mode: hidden-layer biases (discrete states)";
  Real W2[nOut, nHidden] "Online mode: output-layer weights (discrete states)";
  Real b2[nOut] "Online mode: output-layer biases (discrete states)";
  Real W1_next[nHidden, nIn] "Online mode: hidden-layer weights after one more step from the present ones";
  Real b1_next[nHidden] "Online mode: hidden-layer biases after one more step";
  Real W2_next[nOut, nHidden] "Online mode: output-layer weights after one more step";
  Real b2_next[nOut] "Online mode: output-layer biases after one more step";
protected
  final parameter Real t0(unit="s") = if learningMode == 2 then 0 else 1e30 "First weight update (thesis mode: beyond any run, no events)";
  final parameter Real alphaOnline(unit="1") = if learningMode == 2 then alpha else 0 "Learning rate of the online steps";
  final parameter Integer NThesis = if learningMode == 1 then N else 0 "Iterations of the thesis-mode evaluation";
initial equation
  W1_0 = Functions.uniformWeights(nHidden, nIn, seed, scale);
  b1_0 = Functions.uniformVector(nHidden, seed, scale, nHidden*nIn);
  W1 = W1_0;
  b1 = b1_0;
  W2 = W2_0;
  b2 = b2_0;
equation
  // Online mode as in ArmTracking.Neural.PerceptronOnline: the step the next sample will take is
  // evaluated continuously from the weights learnt so far (pre) and committed at the samples.
  (W1_next, b1_next, W2_next, b2_next) = Functions.perceptronStep(pre(W1), pre(b1), pre(W2), pre(b2), x, e,
    alphaOnline);
  when sample(t0, Ts) then
    W1 = W1_next;
    b1 = b1_next;
    W2 = W2_next;
    b2 = b2_next;
  end when;
  y = if learningMode == 1 then Functions.perceptronThesisOutput(x, e, alpha, NThesis, W1_0, b1_0, W2_0, b2_0)
    else Functions.perceptronForward(W1, b1, W2, b2, x);
  E = e*e;
end PerceptronNLearning;
