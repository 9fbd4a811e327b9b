within ArmTracking.Neural.Functions;
function lewisRates
  "Right-hand sides of the weight tuning laws of Lewis, Yesildirek and Liu (1996, Table I): dW/dt = F sigma r' - F sigma' V' x r' - kappa F |r| W, dV/dt = G x (sigma'' W r)' - kappa G |r| V, and the network output W' sigma(V' x)"
  input Real W[:, :] "Output-layer weights [nh + 1, 2], first row multiplies the constant 1";
  input Real V[:, :] "Hidden-layer weights [nx + 1, nh], first row multiplies the constant 1";
  input Real x[:] "Network input [nx] (without the leading 1)";
  input Real r[2] "Filtered tracking error de/dt + Lambda e";
  input Real F "Output-layer adaptation gain (F = F I)";
  input Real G "Hidden-layer adaptation gain (G = G I)";
  input Real kappa "e-modification gain";
  output Real dW[size(W, 1), size(W, 2)] "dW/dt";
  output Real dV[size(V, 1), size(V, 2)] "dV/dt";
  output Real y[2] "Network output W' sigma(V' x)";
protected
  Integer nh = size(V, 2) "Hidden neurons";
  Integer nx = size(x, 1) "Inputs";
  Real xa[size(x, 1) + 1] "Augmented input {1, x}";
  Real sig[size(V, 2) + 1] "Augmented hidden output {1, sigma(V' xa)}";
  Real ds[size(V, 2)] "Sigmoid slopes sigma (1 - sigma): sigma' = [0; diag(ds)]";
  Real n "Net input of one hidden neuron";
  Real wr "Component of W r";
  Real rn "Euclidean norm of r";
algorithm
  // (whole values first: front ends that track loop-carried arrays need them)
  xa := ones(size(x, 1) + 1);
  sig := ones(size(V, 2) + 1);
  ds := zeros(size(V, 2));
  y := zeros(2);
  n := 0;
  for l in 1:nx loop
    xa[l + 1] := x[l];
  end for;
  sig[1] := 1;
  for j in 1:nh loop
    n := 0;
    for l in 1:nx + 1 loop
      n := n + V[l, j]*xa[l];
    end for;
    sig[j + 1] := 1/(1 + exp(-n));
    ds[j] := sig[j + 1]*(1 - sig[j + 1]);
  end for;
  rn := sqrt(r[1]^2 + r[2]^2);
  for i in 1:2 loop
    for j in 1:nh + 1 loop
      y[i] := y[i] + W[j, i]*sig[j];
    end for;
  end for;
  // sigma' V' x: the bias row of sigma' is zero, row j + 1 is ds[j] times hidden net input j.
  dW := W;
  for i in 1:2 loop
    dW[1, i] := F*r[i] - kappa*F*rn*W[1, i];
  end for;
  for j in 1:nh loop
    n := 0;
    for l in 1:nx + 1 loop
      n := n + V[l, j]*xa[l];
    end for;
    n := ds[j]*n;
    for i in 1:2 loop
      dW[j + 1, i] := F*(sig[j + 1] - n)*r[i] - kappa*F*rn*W[j + 1, i];
    end for;
  end for;
  // sigma'' W r: component j is ds[j] (W r)[j + 1]
  dV := V;
  for j in 1:nh loop
    wr := W[j + 1, 1]*r[1] + W[j + 1, 2]*r[2];
    for l in 1:nx + 1 loop
      dV[l, j] := G*xa[l]*ds[j]*wr - kappa*G*rn*V[l, j];
    end for;
  end for;
end lewisRates;
