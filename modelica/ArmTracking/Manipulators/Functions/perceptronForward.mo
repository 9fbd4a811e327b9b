within ArmTracking.Manipulators.Functions;
function perceptronForward
  "Forward pass of a two-layer perceptron of any size (Appendix D.1): y = W2 logsig(W1 x + b1) + b2"
  input Real W1[:, :] "Hidden-layer weights (its rows: the hidden neurons)";
  input Real b1[size(W1, 1)] "Hidden-layer biases";
  input Real W2[:, size(W1, 1)] "Output-layer weights";
  input Real b2[size(W2, 1)] "Output-layer biases";
  input Real x[size(W1, 2)] "Network input";
  output Real y[size(W2, 1)] "Network output (linear output layer)";
protected
  Real a1[size(W1, 1)] "Hidden-layer output (log-sigmoid)";
algorithm
  a1 := W1*x + b1;
  for i in 1:size(W1, 1) loop
    a1[i] := 1/(1 + exp(-a1[i]));
  end for;
  y := W2*a1 + b2;
end perceptronForward;
