within ArmTracking.Neural.Functions;
function thesisOutput "Appendix D's evaluation: weights reset to their initial values, N trainStep iterations on the fixed (x, e), then the forward pass"
  input Real x[2] "Network input";
  input Real e[2] "Teaching signal, target minus output";
  input Real alpha "Learning rate";
  input Integer N "Number of iterations (Appendix D: 39 OTC, 40 FEL)";
  input Real W1_start "Initial value of every element of W1";
  input Real b1_start "Initial value of every element of b1";
  input Real W2_start "Initial value of every element of W2";
  input Real b2_start "Initial value of every element of b2";
  output Real y[2] "Network output with the weights after N iterations";
protected
  Real W1[3, 2] "Hidden-layer weights";
  Real b1[3] "Hidden-layer biases";
  Real W2[2, 3] "Output-layer weights";
  Real b2[2] "Output-layer biases";
  Real W1n[3, 2] "Hidden-layer weights after one more step";
  Real b1n[3] "Hidden-layer biases after one more step";
  Real W2n[2, 3] "Output-layer weights after one more step";
  Real b2n[2] "Output-layer biases after one more step";
  Real a1[3] "Hidden-layer output";
algorithm
  W1 := fill(W1_start, 3, 2);
  b1 := fill(b1_start, 3);
  W2 := fill(W2_start, 2, 3);
  b2 := fill(b2_start, 2);
  // The step results are given values before the loop (rumoca needs every loop-carried
  // variable defined on entry).
  W1n := W1;
  b1n := b1;
  W2n := W2;
  b2n := b2;
  // e is the plant's present controller output: it does not change during the iterations.
  for it in 1:N loop
    (W1n, b1n, W2n, b2n) := trainStep(W1, b1, W2, b2, x, e, alpha);
    W1 := W1n;
    b1 := b1n;
    W2 := W2n;
    b2 := b2n;
  end for;
  (y, a1) := forward(W1, b1, W2, b2, x);
end thesisOutput;
