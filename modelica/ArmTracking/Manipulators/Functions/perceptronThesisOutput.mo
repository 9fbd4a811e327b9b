within ArmTracking.Manipulators.Functions;
function perceptronThesisOutput
  "Thesis-mode evaluation of a two-layer perceptron of any size (ArmTracking.Neural.Functions.thesisOutput generalised): the weights start from W1_0, b1_0, W2_0, b2_0, make N steepest-descent backpropagation steps (eqs 4.14-4.17) on the fixed (x, e), then the forward pass; input, hidden and output sizes from the arrays"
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
  Real a1[size(W1_0, 1)] "Hidden-layer output (log-sigmoid)";
  Real S1[size(W1_0, 1)] "Hidden-layer sensitivity (eq 4.17)";
  Real S2[size(e, 1)] "Output-layer sensitivity -2 e (eq 4.16, linear output layer)";
algorithm
  W1 := W1_0;
  b1 := b1_0;
  W2 := W2_0;
  b2 := b2_0;
  S2 := -2*e;
  for it in 1:N loop
    a1 := W1*x + b1;
    for i in 1:size(W1_0, 1) loop
      a1[i] := 1/(1 + exp(-a1[i]));
    end for;
    S1 := transpose(W2)*S2;
    for i in 1:size(W1_0, 1) loop
      S1[i] := a1[i]*(1 - a1[i])*S1[i];
      for j in 1:size(x, 1) loop
        W1[i, j] := W1[i, j] - alpha*S1[i]*x[j];
      end for;
    end for;
    b1 := b1 - alpha*S1;
    for k in 1:size(e, 1) loop
      for i in 1:size(W1_0, 1) loop
        W2[k, i] := W2[k, i] - alpha*S2[k]*a1[i];
      end for;
    end for;
    b2 := b2 - alpha*S2;
  end for;
  a1 := W1*x + b1;
  for i in 1:size(W1_0, 1) loop
    a1[i] := 1/(1 + exp(-a1[i]));
  end for;
  y := W2*a1 + b2;
end perceptronThesisOutput;
