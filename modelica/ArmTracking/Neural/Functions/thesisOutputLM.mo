within ArmTracking.Neural.Functions;
function thesisOutputLM
  "Appendix D's evaluation with Levenberg-Marquardt: weights reset to their initial values, N lmStep trials towards the fixed target y(initial weights) + e, then the forward pass"
  input Real x[2] "Network input";
  input Real e[2] "Teaching signal, target minus the output of the initial weights";
  input Integer N "Number of Levenberg-Marquardt trials (0: the initial network)";
  input Real mu0 "Damping of the first trial";
  input Real beta "Factor of the mu adaptation";
  input Real muMin "Lower bound of mu";
  input Real muMax "Upper bound of mu";
  input Real W1_start "Initial value of every element of W1";
  input Real b1_start "Initial value of every element of b1";
  input Real W2_start "Initial value of every element of W2";
  input Real b2_start "Initial value of every element of b2";
  output Real y[2] "Network output with the weights after N trials";
protected
  Real W1[3, 2] "Hidden-layer weights";
  Real b1[3] "Hidden-layer biases";
  Real W2[2, 3] "Output-layer weights";
  Real b2[2] "Output-layer biases";
  Real W1n[3, 2] "Hidden-layer weights after one more trial";
  Real b1n[3] "Hidden-layer biases after one more trial";
  Real W2n[2, 3] "Output-layer weights after one more trial";
  Real b2n[2] "Output-layer biases after one more trial";
  Real mu "Present damping";
  Real muN "Damping after one more trial";
  Real t[2] "Target: output of the initial weights plus the teaching signal";
  Real a1[3] "Hidden-layer output";
  Boolean done "The output has reached the target to round-off";
algorithm
  W1 := fill(W1_start, 3, 2);
  b1 := fill(b1_start, 3);
  W2 := fill(W2_start, 2, 3);
  b2 := fill(b2_start, 2);
  W1n := W1;
  b1n := b1;
  W2n := W2;
  b2n := b2;
  mu := mu0;
  muN := mu0;
  (y, a1) := forward(W1, b1, W2, b2, x);
  t := y + e;
  done := false;
  for it in 1:N loop
    // At round-off the remaining trials could only be rejected or change y below round-off:
    // skip them (a one-sample fit converges in a few trials; the rest would cost 17 x 17 solves).
    if not done then
      done := (t - y)*(t - y) <= 1e-26*(1 + t*t);
    end if;
    if not done then
      // the residual is recomputed from the present weights: LM minimises |t - y(w)|^2
      (W1n, b1n, W2n, b2n, muN) := lmStep(W1, b1, W2, b2, x, t - y, mu, beta, muMin, muMax);
      W1 := W1n;
      b1 := b1n;
      W2 := W2n;
      b2 := b2n;
      mu := muN;
      (y, a1) := forward(W1, b1, W2, b2, x);
    end if;
  end for;
end thesisOutputLM;
