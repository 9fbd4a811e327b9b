within ArmTracking.Neural;
block NNLewis
  "Two-layer neural robot controller of Lewis, Yesildirek and Liu (1996): tau = W' sigma(V' x) + Kv r - v, v = -Kz (||Z||_F + Zb) r, weights tuned in continuous time with e-modification (weights are continuous states)"
  parameter Integer nx = 7 "Network inputs (without the constant 1) [1]";
  parameter Integer nh = 6 "Hidden neurons (log-sigmoid) [1]";
  parameter Real Kv[2](each unit="N.m.s/rad") = {5e-3, 5e-3} "Gain on the filtered error of each motor";
  parameter Real F(unit="1") = 0.02 "Output-layer adaptation gain (F = F I)";
  parameter Real G(unit="1") = 0.5 "Hidden-layer adaptation gain (G = G I)";
  parameter Real kappa(unit="1") = 0.01 "e-modification gain";
  parameter Real Kz(unit="N.m.s/rad") = 1e-4 "Robustifying gain";
  parameter Real Zb(unit="1") = 1 "Bound assumed on the norm of the ideal weights";
  parameter Real V_scale(unit="1") = 0.5 "Amplitude of the initial hidden-layer weights (W starts at zero)";
  parameter Real V_start[nx + 1, nh] = {{V_scale*sin(12.9898*l + 78.233*j) for j in 1:nh} for l in 1:nx + 1}
    "Initial hidden-layer weights: fixed pseudo-random spread in [-V_scale, V_scale] (the same formula in tests/neural)";
  Interfaces.RealInput x[nx] "Network input (scaled errors and desired trajectory)";
  Interfaces.RealInput r[2] "Filtered tracking error de/dt + Lambda e of each motor (rad/s)";
  Interfaces.RealOutput tau[2] "Torque command of each motor (N.m, motor side)";
  Interfaces.RealOutput y[2] "Network part W' sigma(V' x) of the torque command (N.m)";
  Interfaces.RealOutput normZ "Frobenius norm of the weights ||diag(W, V)||_F";
  Real W[nh + 1, 2](each start=0, each fixed=true) "Output-layer weights (continuous states)";
  Real V[nx + 1, nh](start=V_start, each fixed=true) "Hidden-layer weights (continuous states)";
  Real dW[nh + 1, 2] "Right-hand side of the W tuning law";
  Real dV[nx + 1, nh] "Right-hand side of the V tuning law";
equation
  (dW, dV, y) = Functions.lewisRates(W, V, x, r, F, G, kappa);
  der(W) = dW;
  der(V) = dV;
  normZ = sqrt(sum(W .* W) + sum(V .* V));
  tau = y + Kv .* r + Kz*(normZ + Zb)*r;
  annotation(Documentation(info="<html>
<p>F. L. Lewis, A. Yesildirek and K. Liu, \"Multilayer neural-net robot controller with guaranteed
tracking performance\", IEEE Trans. Neural Networks 7(2), 1996, pp. 388-399, Table I:
filtered error r = de/dt + Lambda e (formed by the scenario), control
tau = W' sigma(V' x) + Kv r - v with the robustifying term v = -Kz (||Z||_F + Zb) r, and the tuning laws
dW/dt = F sigma r' - F sigma' V' x r' - kappa F ||r|| W,
dV/dt = G x (sigma'' W r)' - kappa G ||r|| V
(Functions.lewisRates), sigma the log-sigmoid with a leading 1 for the output bias, x with a
leading 1 for the hidden biases. The weights are continuous states; there is no offline training:
W starts at zero (the controller is then a PD on r), V at a fixed pseudo-random spread.</p>
<p>F, G, kappa are scalars times the identity. The theorem bounds r and the weights for any
positive gains once Kv is large enough against the approximation error; the values here are a
choice for the motor-side scale of the thesis's arm (torques of about 0.1 N.m, errors of
0.1-1 rad): see Scenarios.ArmNNLewis.</p>
</html>"));
end NNLewis;
