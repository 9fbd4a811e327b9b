within ArmTracking.Examples;
model RCTTraining
  "Reference-compensation network fed with known time functions as input and training signal: its weights after k samples are compared with an independent NumPy implementation (complex-step derivatives of the forward pass)"
  parameter Real Ts(unit="s") = 0.1 "Sample period of the weight updates";
  parameter Real eta(unit="1") = 0.05 "Learning rate";
  Neural.RCT nn(nx=3, nh=4, eta=eta, Ts=Ts, Kp=2, Kd=0.5, V_scale=0.8) "Network under test";
  output Real x[3] "Network input";
  output Real v[2] "Training signal";
  output Real V[4, 4] "Hidden-layer weights";
  output Real W[4, 5] "Output-layer weights";
  output Real phi_p[2] "Position compensation";
  output Real phi_v[2] "Velocity compensation";
equation
  x = {sin(2*time), 0.5 + time, cos(3*time)};
  v = {1.5*cos(time), -0.8 + 2*time};
  nn.x = x;
  nn.v = v;
  V = nn.V;
  W = nn.W;
  phi_p = nn.phi_p;
  phi_v = nn.phi_v;
  annotation(experiment(StopTime=0.55, Interval=0.05, Tolerance=1e-8));
end RCTTraining;
