within ArmTracking.Neural.Functions;
function rctForward
  "Reference-compensation network: h = tanh(V [x; 1]), y = W [h; 1]; y = {phi_p1, phi_p2, phi_v1, phi_v2} (position and velocity reference compensations)"
  input Real V[:, :] "Hidden-layer weights [nh, nx + 1], last column the biases";
  input Real W[:, :] "Output-layer weights [4, nh + 1], last column the biases";
  input Real x[:] "Network input [nx]";
  output Real y[size(W, 1)] "Network output";
  output Real h[size(V, 1)] "Hidden-layer output";
protected
  Integer nh = size(V, 1) "Hidden neurons";
  Integer nx = size(x, 1) "Inputs";
  Real n "Net input of one hidden neuron";
algorithm
  for j in 1:nh loop
    n := V[j, nx + 1];
    for l in 1:nx loop
      n := n + V[j, l]*x[l];
    end for;
    h[j] := tanh(n);
  end for;
  for k in 1:size(W, 1) loop
    y[k] := W[k, nh + 1];
    for j in 1:nh loop
      y[k] := y[k] + W[k, j]*h[j];
    end for;
  end for;
end rctForward;
