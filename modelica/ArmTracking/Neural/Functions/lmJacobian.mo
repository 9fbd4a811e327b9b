within ArmTracking.Neural.Functions;
function lmJacobian
  "Jacobian of the 2-3-2 perceptron's outputs with respect to its 17 weights and biases, ordered w = {W1 row by row, b1, W2 row by row, b2}"
  input Real W1[3, 2] "Hidden-layer weights";
  input Real b1[3] "Hidden-layer biases";
  input Real W2[2, 3] "Output-layer weights";
  input Real b2[2] "Output-layer biases";
  input Real x[2] "Network input";
  output Real J[2, 17] "J[k, p] = dy[k]/dw[p]";
  output Real y[2] "Network output at these weights";
protected
  Real a1[3] "Hidden-layer output";
  Real d1 "Derivative a1 (1 - a1) of one hidden neuron";
algorithm
  (y, a1) := forward(W1, b1, W2, b2, x);
  J := zeros(2, 17);
  for k in 1:2 loop
    for i in 1:3 loop
      d1 := a1[i]*(1 - a1[i]);
      // W1[i, j] at p = 2 (i - 1) + j: y[k] depends on it through W2[k, i] a1[i]
      for j in 1:2 loop
        J[k, 2*(i - 1) + j] := W2[k, i]*d1*x[j];
      end for;
      // b1[i] at p = 6 + i
      J[k, 6 + i] := W2[k, i]*d1;
      // W2[k, i] at p = 9 + 3 (k - 1) + i: only output k depends on row k of W2
      J[k, 9 + 3*(k - 1) + i] := a1[i];
    end for;
    // b2[k] at p = 15 + k
    J[k, 15 + k] := 1;
  end for;
end lmJacobian;
