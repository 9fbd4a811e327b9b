within ArmTracking.Neural;
block PerceptronLMOnline
  "Online mode with Levenberg-Marquardt (learningMode = 4): weights and damping mu are discrete states, one Levenberg-Marquardt trial on the present sample every Ts seconds"
  parameter Real Ts(unit="s") = 1e-3 "Sample period of the weight updates";
  parameter Real t0(unit="s") = 0 "Time of the first weight update";
  parameter Boolean enabled = true "false: the weights stay at their initial values (a network carried but not used)";
  parameter Real mu0(unit="1") = 10 "Initial damping";
  parameter Real beta(unit="1") = 10 "mu is divided by beta after a successful trial, multiplied after a failed one";
  parameter Real muMin(unit="1") = 10 "Lower bound of mu (sets the largest share of the teaching signal one sample may take over)";
  parameter Real muMax(unit="1") = 1e10 "Upper bound of mu";
  parameter Real W1_start(unit="1") = 0.5 "Initial value of every hidden-layer weight (Appendix D)";
  parameter Real b1_start(unit="1") = -0.3 "Initial value of every hidden-layer bias (Appendix D)";
  parameter Real W2_start(unit="1") = 0.2 "Initial value of every output-layer weight (Appendix D)";
  parameter Real b2_start(unit="1") = -1 "Initial value of every output-layer bias (Appendix D)";
  Interfaces.RealInput x[2] "Network input (OTC: joint angles; FEL: desired motor angles)";
  Interfaces.RealInput e[2] "Teaching signal, target minus output (OTC: PD + FFC outputs; FEL: PD outputs)";
  Interfaces.RealOutput y[2] "Network output (OTC: torques; FEL: voltages)";
  Real W1[3, 2](start=fill(W1_start, 3, 2), fixed=fill(true, 3, 2)) "Hidden-layer weights (discrete states)";
  Real b1[3](start=fill(b1_start, 3), fixed=fill(true, 3)) "Hidden-layer biases (discrete states)";
  Real W2[2, 3](start=fill(W2_start, 2, 3), fixed=fill(true, 2, 3)) "Output-layer weights (discrete states)";
  Real b2[2](start=fill(b2_start, 2), fixed=fill(true, 2)) "Output-layer biases (discrete states)";
  Real mu(start=mu0, fixed=true) "Damping (discrete state)";
  Real W1_next[3, 2] "Hidden-layer weights after one more trial from the present ones";
  Real b1_next[3] "Hidden-layer biases after one more trial";
  Real W2_next[2, 3] "Output-layer weights after one more trial";
  Real b2_next[2] "Output-layer biases after one more trial";
  Real mu_next "Damping after one more trial";
  Real a1[3] "Hidden-layer output";
equation
  // As PerceptronOnline: the trial the next sample will make is evaluated continuously from
  // the committed weights (pre) and the present signals, and the when-clause only copies it.
  (W1_next, b1_next, W2_next, b2_next, mu_next) = Functions.lmStep(pre(W1), pre(b1), pre(W2), pre(b2), x, e,
    pre(mu), beta, muMin, muMax, enabled);
  when sample(t0, Ts) then
    W1 = W1_next;
    b1 = b1_next;
    W2 = W2_next;
    b2 = b2_next;
    mu = mu_next;
  end when;
  (y, a1) = Functions.forward(W1, b1, W2, b2, x);
end PerceptronLMOnline;
