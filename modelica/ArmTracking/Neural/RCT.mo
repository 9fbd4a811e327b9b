within ArmTracking.Neural;
block RCT
  "Reference compensation technique (Jung and Hsia): a two-layer network whose outputs phi_p, phi_v are added to the position and velocity references of the two PD loops, trained online (one step every Ts) on the training signal v = Kp e + Kd de/dt"
  parameter Integer nx = 3 "Network inputs [1]";
  parameter Integer nh = 8 "Hidden neurons (tanh) [1]";
  parameter Real eta(unit="1") = 2e-4 "Learning rate";
  parameter Real Ts(unit="s") = 0.01 "Sample period of the weight updates";
  parameter Real Kp(unit="V/rad") = 9.42 "Gain of the PD loops, weighting phi_p in the compensation";
  parameter Real Kd(unit="V.s/rad") = 0.0345 "Gain of the PD loops, weighting phi_v in the compensation";
  parameter Real V_scale(unit="1") = 0.5 "Amplitude of the initial hidden-layer weights";
  parameter Real V_start[nh, nx + 1] = {{V_scale*sin(12.9898*j + 78.233*l) for l in 1:nx + 1} for j in 1:nh}
    "Initial hidden-layer weights: fixed pseudo-random spread in [-V_scale, V_scale] (the same formula in tests/neural)";
  Interfaces.RealInput x[nx] "Network input (scaled desired trajectory)";
  Interfaces.RealInput v[2] "Training signal of each motor: Kp e + Kd de/dt, the PD output on the uncompensated error (V)";
  Interfaces.RealOutput phi_p[2] "Compensation added to the position references (rad)";
  Interfaces.RealOutput phi_v[2] "Compensation added to the velocity references (rad/s)";
  Real V[nh, nx + 1](start=V_start, each fixed=true) "Hidden-layer weights (discrete states)";
  Real W[4, nh + 1](each start=0, each fixed=true) "Output-layer weights (discrete states, zero at start)";
  Real V_next[nh, nx + 1] "Hidden-layer weights after one more step";
  Real W_next[4, nh + 1] "Output-layer weights after one more step";
  Real y[4] "Network output {phi_p1, phi_p2, phi_v1, phi_v2}";
  Real h[nh] "Hidden-layer output";
equation
  // As PerceptronOnline: the step from the weights learnt so far is evaluated continuously and
  // committed at the samples, so the when-clause only copies.
  (V_next, W_next) = Functions.rctStep(pre(V), pre(W), x, v, eta, Kp, Kd);
  when sample(0, Ts) then
    V = V_next;
    W = W_next;
  end when;
  (y, h) = Functions.rctForward(V, W, x);
  phi_p = {y[1], y[2]};
  phi_v = {y[3], y[4]};
  annotation(Documentation(info="<html>
<p>Reference compensation technique (RCT) as described by S. Jung and T. C. Hsia,
\"Neural network reference compensation technique for position control of robot manipulators\",
Proc. IEEE Int. Conf. on Neural Networks, 1996, pp. 1765-1770, and \"Neural network inverse control
techniques for PD controlled robot manipulator\", Robotica 18(3), 2000, pp. 305-314: the PD
controllers are kept as they are and the network modifies their references,
u = Kp (e + phi_p) + Kd (de/dt + phi_v). The training signal is the PD output on the tracking error,
v = Kp e + Kd de/dt (Jung and Hsia's v = Kd de/dt + Kp e, which is zero exactly when the error
dynamics of the compensated loop are at rest), and the weights follow gradient descent on
E = v'v/2 with dv/dw taken as -dc/dw, c = Kp phi_p + Kd phi_v (the voltage that the compensation
adds): dw = eta v' dc/dw.</p>
<p>Network: h = tanh(V [x; 1]), [phi_p; phi_v] = W [h; 1]; W starts at zero (no compensation),
V at a fixed pseudo-random spread so that the hidden neurons differ. The update is sampled (every
Ts, as the online perceptron); Functions.rctStep holds the rule.</p>
<p>Choice of the learning rate: one step changes the compensation by about eta Kp^2 |[h; 1]|^2 v
and the PD loop answers with about the same change of v of opposite sign, so the sampled loop is
stable for eta Kp^2 (nh + 1) &lt; 2; eta = 2e-4 with nh = 8 gives 0.16.</p>
</html>"));
end RCT;
