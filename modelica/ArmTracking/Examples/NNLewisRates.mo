within ArmTracking.Examples;
model NNLewisRates
  "The Lewis tuning laws' right-hand sides at given weights, input and filtered error (parameters the test sets to random values): checked against an independent NumPy statement of Lewis, Yesildirek and Liu (1996), Table I"
  parameter Integer nx = 3 "Network inputs [1]";
  parameter Integer nh = 4 "Hidden neurons [1]";
  parameter Real W0[nh + 1, 2] = zeros(nh + 1, 2) "Output-layer weights";
  parameter Real V0[nx + 1, nh] = zeros(nx + 1, nh) "Hidden-layer weights";
  parameter Real x0[nx] = zeros(nx) "Network input";
  parameter Real r0[2] = zeros(2) "Filtered error";
  parameter Real F(unit="1") = 0.7 "Output-layer adaptation gain";
  parameter Real G(unit="1") = 1.3 "Hidden-layer adaptation gain";
  parameter Real kappa(unit="1") = 0.2 "e-modification gain";
  output Real dW[nh + 1, 2] "dW/dt";
  output Real dV[nx + 1, nh] "dV/dt";
  output Real y[2] "Network output";
equation
  (dW, dV, y) = Neural.Functions.lewisRates(W0, V0, x0, r0, F, G, kappa);
  annotation(experiment(StopTime=0.1, Interval=0.1));
end NNLewisRates;
