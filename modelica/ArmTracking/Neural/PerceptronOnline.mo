within ArmTracking.Neural;
block PerceptronOnline
  "Online mode (learningMode = 2): the weights are discrete states that persist, one steepest-descent step (eqs 4.14-4.17) every Ts seconds"
  parameter Real Ts(unit="s") = 1e-3 "Sample period of the weight updates";
  parameter Real t0(unit="s") = 0 "Time of the first weight update";
  parameter Real alpha(unit="1") = 0.1 "Learning rate (thesis: 0.1)";
  parameter Real W1_start(unit="1") = 0.5 "Initial value of every hidden-layer weight (Appendix D)";
  parameter Real b1_start(unit="1") = -0.3 "Initial value of every hidden-layer bias (Appendix D)";
  parameter Real W2_start(unit="1") = 0.2 "Initial value of every output-layer weight (Appendix D)";
  parameter Real b2_start(unit="1") = -1 "Initial value of every output-layer bias (Appendix D)";
  Interfaces.RealInput x[2] "Network input (OTC: joint angles; FEL: desired motor angles)";
  Interfaces.RealInput e[2] "Teaching signal, target minus output (OTC: PD + FFC outputs; FEL: PD outputs)";
  Interfaces.RealOutput y[2] "Network output (OTC: torques; FEL: voltages)";
  Interfaces.RealOutput E "Performance index e'e (eq 4.4)";
  Real W1[3, 2](start=fill(W1_start, 3, 2), fixed=fill(true, 3, 2)) "Hidden-layer weights (discrete states)";
  Real b1[3](start=fill(b1_start, 3), fixed=fill(true, 3)) "Hidden-layer biases (discrete states)";
  Real W2[2, 3](start=fill(W2_start, 2, 3), fixed=fill(true, 2, 3)) "Output-layer weights (discrete states)";
  Real b2[2](start=fill(b2_start, 2), fixed=fill(true, 2)) "Output-layer biases (discrete states)";
  Real W1_next[3, 2] "Hidden-layer weights after one more step from the present ones";
  Real b1_next[3] "Hidden-layer biases after one more step";
  Real W2_next[2, 3] "Output-layer weights after one more step";
  Real b2_next[2] "Output-layer biases after one more step";
  Real a1[3] "Hidden-layer output";
equation
  // The step that the next sample will take: the rule of Functions.trainStep applied to the weights
  // learnt so far (pre) and the present signals. Evaluated continuously, committed at the samples;
  // the when-equations then only copy (variable = expression), which keeps the when-clause free of
  // function calls.
  (W1_next, b1_next, W2_next, b2_next) = Functions.trainStep(pre(W1), pre(b1), pre(W2), pre(b2), x, e, alpha);
  when sample(t0, Ts) then
    W1 = W1_next;
    b1 = b1_next;
    W2 = W2_next;
    b2 = b2_next;
  end when;
  (y, a1) = Functions.forward(W1, b1, W2, b2, x);
  E = e*e;
end PerceptronOnline;
