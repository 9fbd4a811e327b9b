within ArmTracking.Neural.Functions;
function forward "Forward pass of the two-layer perceptron (Appendix D.1): a1 = logsig(W1*x + b1), y = W2*a1 + b2"
  input Real W1[3, 2] "Hidden-layer weights";
  input Real b1[3] "Hidden-layer biases";
  input Real W2[2, 3] "Output-layer weights";
  input Real b2[2] "Output-layer biases";
  input Real x[2] "Network input";
  output Real y[2] "Network output (linear output layer)";
  output Real a1[3] "Hidden-layer output";
algorithm
  a1 := logSig(W1*x + b1);
  y := W2*a1 + b2;
end forward;
