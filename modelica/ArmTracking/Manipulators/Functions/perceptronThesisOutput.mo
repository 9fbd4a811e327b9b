within ArmTracking.Manipulators.Functions;
function perceptronThesisOutput
  "Thesis-mode evaluation of a two-layer perceptron of any size (ArmTracking.Neural.Functions.thesisOutput generalised): the weights start from W1_0, b1_0, W2_0, b2_0, make N steepest-descent backpropagation steps (eqs 4.14-4.17, perceptronStep) on the fixed (x, e), then the forward pass; input, hidden and output sizes from the arrays"
  input Real x[:] "Network input";
  input Real e[:] "Teaching signal, target minus output";
  input Real alpha "Learning rate";
  input Integer N "Number of iterations";
  input Real W1_0[:, size(x, 1)] "Initial hidden-layer weights (its rows: the hidden neurons)";
  input Real b1_0[size(W1_0, 1)] "Initial hidden-layer biases";
  input Real W2_0[size(e, 1), size(W1_0, 1)] "Initial output-layer weights";
  input Real b2_0[size(e, 1)] "Initial output-layer biases";
  output Real y[size(e, 1)] "Network output with the weights after N iterations";
protected
  Real W1[size(W1_0, 1), size(x, 1)] "Hidden-layer weights";
  Real b1[size(W1_0, 1)] "Hidden-layer biases";
  Real W2[size(e, 1), size(W1_0, 1)] "Output-layer weights";
  Real b2[size(e, 1)] "Output-layer biases";
  Real W1n[size(W1_0, 1), size(x, 1)] "Hidden-layer weights after the step";
  Real b1n[size(W1_0, 1)] "Hidden-layer biases after the step";
  Real W2n[size(e, 1), size(W1_0, 1)] "Output-layer weights after the step";
  Real b2n[size(e, 1)] "Output-layer biases after the step";
algorithm
  W1 := W1_0;
  b1 := b1_0;
  W2 := W2_0;
  b2 := b2_0;
  W1n := W1_0;
  b1n := b1_0;
  W2n := W2_0;
  b2n := b2_0;
  for it in 1:N loop
    (W1n, b1n, W2n, b2n) := perceptronStep(W1, b1, W2, b2, x, e, alpha);
    W1 := W1n;
    b1 := b1n;
    W2 := W2n;
    b2 := b2n;
  end for;
  y := perceptronForward(W1, b1, W2, b2, x);
end perceptronThesisOutput;
