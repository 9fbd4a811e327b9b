within ArmTracking.Neural.Functions;
function trainStep "One steepest-descent backpropagation iteration (eqs 4.14-4.17) on the teaching signal e = target - output"
  input Real W1[3, 2] "Hidden-layer weights before the step";
  input Real b1[3] "Hidden-layer biases before the step";
  input Real W2[2, 3] "Output-layer weights before the step";
  input Real b2[2] "Output-layer biases before the step";
  input Real x[2] "Network input";
  input Real e[2] "Teaching signal, target minus output (Appendix D: the PD, or PD + FFC, outputs)";
  input Real alpha "Learning rate";
  output Real W1n[3, 2] "Hidden-layer weights after the step";
  output Real b1n[3] "Hidden-layer biases after the step";
  output Real W2n[2, 3] "Output-layer weights after the step";
  output Real b2n[2] "Output-layer biases after the step";
protected
  Real n1[3] "Hidden-layer net input, from the weights before the step";
  Real a1[3] "Hidden-layer output";
  Real Fdot1[3, 3] "Derivative of the hidden activations, diag(a1 (1 - a1)) (log-sigmoid)";
  Real Fdot2[2, 2] "Derivative of the linear output activations (identity)";
  Real S1[3] "Hidden-layer sensitivity dE/dn1 (eq 4.17)";
  Real S2[2] "Output-layer sensitivity dE/dn2 (eq 4.16)";
algorithm
  // The hidden layer is recomputed from the present weights (Appendix D's equation for n1 would
  // form an algebraic loop with the algorithm that assigns the weights).
  n1 := W1*x + b1;
  a1 := logSig(n1);
  Fdot2 := identity(2);
  // Sign: with e = target - output and E = e'e, dE/dn2 = -2 Fdot2 e (Appendix D: S2 = -2*Fdot2*[PD.y; PD1.y]).
  S2 := -2*Fdot2*e;
  Fdot1 := zeros(3, 3);
  for i in 1:3 loop
    Fdot1[i, i] := a1[i]*(1 - a1[i]);
  end for;
  S1 := Fdot1*transpose(W2)*S2;
  // eqs 4.14-4.15: W^m := W^m - alpha S^m (a^(m-1))', b^m := b^m - alpha S^m, a^0 = x.
  // (W1n, W2n are given whole values first: front ends that track loop-carried arrays need them.)
  W1n := W1;
  W2n := W2;
  for i in 1:3 loop
    for j in 1:2 loop
      W1n[i, j] := W1[i, j] - alpha*S1[i]*x[j];
    end for;
  end for;
  b1n := b1 - alpha*S1;
  for k in 1:2 loop
    for i in 1:3 loop
      W2n[k, i] := W2[k, i] - alpha*S2[k]*a1[i];
    end for;
  end for;
  b2n := b2 - alpha*S2;
end trainStep;
