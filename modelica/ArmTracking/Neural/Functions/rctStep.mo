within ArmTracking.Neural.Functions;
function rctStep
  "One update of the reference-compensation network (Jung and Hsia): gradient descent on E = v'v/2, v the training signal (PD output on the uncompensated error), through the compensation c = Kp phi_p + Kd phi_v"
  input Real V[:, :] "Hidden-layer weights before the step [nh, nx + 1]";
  input Real W[:, :] "Output-layer weights before the step [4, nh + 1]";
  input Real x[:] "Network input [nx]";
  input Real v[2] "Training signal of each motor, Kp e + Kd de/dt (V)";
  input Real eta "Learning rate";
  input Real Kp "PD proportional gain (V/rad)";
  input Real Kd "PD derivative gain (V.s/rad)";
  output Real Vn[size(V, 1), size(V, 2)] "Hidden-layer weights after the step";
  output Real Wn[size(W, 1), size(W, 2)] "Output-layer weights after the step";
protected
  Integer nh = size(V, 1) "Hidden neurons";
  Integer nx = size(x, 1) "Inputs";
  Real y[4] "Network output before the step (unused)";
  Real h[size(V, 1)] "Hidden-layer output";
  Real d[4] "Output sensitivities: v_i times dc_i/dy_k (Kp for phi_p, Kd for phi_v)";
  Real s "Back-propagated sensitivity of one hidden neuron";
algorithm
  // The motor voltage is Kp (e + phi_p) + Kd (de/dt + phi_v) = v + c: one more volt of c answers
  // the PD loop with about one volt less of v, so dE/dw = -v dc/dw and the step is +eta v dc/dw.
  (y, h) := rctForward(V, W, x);
  d := {Kp*v[1], Kp*v[2], Kd*v[1], Kd*v[2]};
  Wn := W;
  Vn := V;
  for k in 1:4 loop
    for j in 1:nh loop
      Wn[k, j] := W[k, j] + eta*d[k]*h[j];
    end for;
    Wn[k, nh + 1] := W[k, nh + 1] + eta*d[k];
  end for;
  for j in 1:nh loop
    s := 0;
    for k in 1:4 loop
      s := s + d[k]*W[k, j];
    end for;
    s := s*(1 - h[j]^2);
    for l in 1:nx loop
      Vn[j, l] := V[j, l] + eta*s*x[l];
    end for;
    Vn[j, nx + 1] := V[j, nx + 1] + eta*s;
  end for;
end rctStep;
