within ArmTracking.Manipulators.Functions;
function perceptronStep
  "One steepest-descent backpropagation step (eqs 4.14-4.17, Appendix D) of a two-layer perceptron of any size (log-sigmoid hidden layer, linear output layer) on the teaching signal e = target - output: the n-joint form of ArmTracking.Neural.Functions.trainStep"
  input Real W1[:, :] "Hidden-layer weights before the step (its rows: the hidden neurons)";
  input Real b1[size(W1, 1)] "Hidden-layer biases before the step";
  input Real W2[:, size(W1, 1)] "Output-layer weights before the step";
  input Real b2[size(W2, 1)] "Output-layer biases before the step";
  input Real x[size(W1, 2)] "Network input";
  input Real e[size(W2, 1)] "Teaching signal, target minus output";
  input Real alpha "Learning rate";
  output Real W1n[size(W1, 1), size(W1, 2)] "Hidden-layer weights after the step";
  output Real b1n[size(W1, 1)] "Hidden-layer biases after the step";
  output Real W2n[size(W2, 1), size(W1, 1)] "Output-layer weights after the step";
  output Real b2n[size(W2, 1)] "Output-layer biases after the step";
protected
  Real a1[size(W1, 1)] "Hidden-layer output (log-sigmoid) with the weights before the step";
  Real S1[size(W1, 1)] "Hidden-layer sensitivity (eq 4.17)";
  Real S2[size(W2, 1)] "Output-layer sensitivity -2 e (eq 4.16, linear output layer)";
algorithm
  a1 := W1*x + b1;
  for i in 1:size(W1, 1) loop
    a1[i] := 1/(1 + exp(-a1[i]));
  end for;
  S2 := -2*e;
  S1 := transpose(W2)*S2;
  W1n := W1;
  W2n := W2;
  for i in 1:size(W1, 1) loop
    S1[i] := a1[i]*(1 - a1[i])*S1[i];
    for j in 1:size(W1, 2) loop
      W1n[i, j] := W1[i, j] - alpha*S1[i]*x[j];
    end for;
  end for;
  b1n := b1 - alpha*S1;
  for k in 1:size(W2, 1) loop
    for i in 1:size(W1, 1) loop
      W2n[k, i] := W2[k, i] - alpha*S2[k]*a1[i];
    end for;
  end for;
  b2n := b2 - alpha*S2;
end perceptronStep;
