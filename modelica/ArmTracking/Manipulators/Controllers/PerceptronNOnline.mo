within ArmTracking.Manipulators.Controllers;
block PerceptronNOnline
  "Two-layer perceptron nIn-nHidden-nOut in the online learning mode: the weights are discrete states that persist, one steepest-descent step (eqs 4.14-4.17, Functions.perceptronStep) every Ts seconds; the n-joint form of ArmTracking.Neural.PerceptronOnline"
  parameter Integer nIn(min=1) "Number of inputs";
  parameter Integer nOut(min=1) "Number of outputs";
  parameter Integer nHidden(min=1) = 3 "Number of hidden neurons";
  parameter Real Ts(unit="s") = 1e-3 "Sample period of the weight updates";
  parameter Real t0(unit="s") = 0 "Time of the first weight update";
  parameter Real alpha(unit="1") = 0.1 "Learning rate";
  parameter Real W1_0[nHidden, nIn] = fill(0.5, nHidden, nIn) "Initial hidden-layer weights";
  parameter Real b1_0[nHidden] = fill(-0.3, nHidden) "Initial hidden-layer biases";
  parameter Real W2_0[nOut, nHidden] = fill(0.2, nOut, nHidden) "Initial output-layer weights";
  parameter Real b2_0[nOut] = fill(-1, nOut) "Initial output-layer biases";
  ArmTracking.Interfaces.RealInput x[nIn] "Network input";
  ArmTracking.Interfaces.RealInput e[nOut] "Teaching signal, target minus output";
  ArmTracking.Interfaces.RealOutput y[nOut] "Network output";
  ArmTracking.Interfaces.RealOutput E "Performance index e'e (eq 4.4)";
  Real W1[nHidden, nIn] "Hidden-layer weights (discrete states)";
  Real b1[nHidden] "Hidden-layer biases (discrete states)";
  Real W2[nOut, nHidden] "Output-layer weights (discrete states)";
  Real b2[nOut] "Output-layer biases (discrete states)";
  Real W1_next[nHidden, nIn] "Hidden-layer weights after one more step from the present ones";
  Real b1_next[nHidden] "Hidden-layer biases after one more step";
  Real W2_next[nOut, nHidden] "Output-layer weights after one more step";
  Real b2_next[nOut] "Output-layer biases after one more step";
initial equation
  W1 = W1_0;
  b1 = b1_0;
  W2 = W2_0;
  b2 = b2_0;
equation
  // As in ArmTracking.Neural.PerceptronOnline: the step the next sample will take is evaluated
  // continuously from the weights learnt so far (pre) and committed at the samples.
  (W1_next, b1_next, W2_next, b2_next) = Functions.perceptronStep(pre(W1), pre(b1), pre(W2), pre(b2), x, e, alpha);
  when sample(t0, Ts) then
    W1 = W1_next;
    b1 = b1_next;
    W2 = W2_next;
    b2 = b2_next;
  end when;
  y = Functions.perceptronForward(W1, b1, W2, b2, x);
  E = e*e;
end PerceptronNOnline;
