within ArmTracking.Neural.Functions;
function lmStep
  "One Levenberg-Marquardt trial on one sample: target t = y(w) + e, (J'J + mu I) dw = J'e, the step is kept if it lowers |t - y|^2 (then mu := mu/beta), else rejected (mu := mu beta)"
  input Real W1[3, 2] "Hidden-layer weights before the step";
  input Real b1[3] "Hidden-layer biases before the step";
  input Real W2[2, 3] "Output-layer weights before the step";
  input Real b2[2] "Output-layer biases before the step";
  input Real x[2] "Network input";
  input Real e[2] "Teaching signal, target minus present output";
  input Real mu "Damping of this trial";
  input Real beta = 10 "Factor by which mu is divided after a success and multiplied after a failure";
  input Real muMin = 1e-6 "Lower bound of mu";
  input Real muMax = 1e10 "Upper bound of mu";
  input Boolean enabled = true "false: return the weights and mu unchanged (an unused network)";
  output Real W1n[3, 2] "Hidden-layer weights after the trial";
  output Real b1n[3] "Hidden-layer biases after the trial";
  output Real W2n[2, 3] "Output-layer weights after the trial";
  output Real b2n[2] "Output-layer biases after the trial";
  output Real muNext "Damping for the next trial";
protected
  Real J[2, 17] "Jacobian of the outputs";
  Real y[2] "Output before the step";
  Real t[2] "Target";
  Real A[17, 17] "J'J + mu I";
  Real g[17] "J'e";
  Real dw[17] "Weight step";
  Real yTrial[2] "Output with the trial weights";
  Real a1[3] "Hidden-layer output with the trial weights";
  Real W1t[3, 2] "Trial hidden-layer weights";
  Real b1t[3] "Trial hidden-layer biases";
  Real W2t[2, 3] "Trial output-layer weights";
  Real b2t[2] "Trial output-layer biases";
algorithm
  W1n := W1;
  b1n := b1;
  W2n := W2;
  b2n := b2;
  muNext := mu;
  if enabled then
    (J, y) := lmJacobian(W1, b1, W2, b2, x);
    t := y + e;
    for p in 1:17 loop
      g[p] := J[1, p]*e[1] + J[2, p]*e[2];
      for q in 1:17 loop
        A[p, q] := J[1, p]*J[1, q] + J[2, p]*J[2, q];
      end for;
      A[p, p] := A[p, p] + mu;
    end for;
    dw := choleskySolve(A, g);
    W1t := W1;
    W2t := W2;
    for i in 1:3 loop
      for j in 1:2 loop
        W1t[i, j] := W1[i, j] + dw[2*(i - 1) + j];
      end for;
      b1t[i] := b1[i] + dw[6 + i];
    end for;
    for k in 1:2 loop
      for i in 1:3 loop
        W2t[k, i] := W2[k, i] + dw[9 + 3*(k - 1) + i];
      end for;
      b2t[k] := b2[k] + dw[15 + k];
    end for;
    (yTrial, a1) := forward(W1t, b1t, W2t, b2t, x);
    if (t - yTrial)*(t - yTrial) < e*e then
      W1n := W1t;
      b1n := b1t;
      W2n := W2t;
      b2n := b2t;
      muNext := max(mu/beta, muMin);
    else
      muNext := min(mu*beta, muMax);
    end if;
  end if;
end lmStep;
