within ArmTracking.Neural;
block Perceptron
  "Two-layer perceptron 2-3-2 with a learning-mode switch: 1 = thesis mode (PerceptronThesis), 2 = online mode (PerceptronOnline); both are computed, the mode selects the output"
  parameter Integer learningMode = 1 "1: thesis (weights reset at every evaluation, N iterations on the present error); 2: online (weights persist, one iteration every Ts) [1]";
  parameter Integer N = 39 "Thesis mode: iterations per evaluation (Appendix D: 39 OTC, 40 FEL) [1]";
  parameter Real alpha(unit="1") = 0.1 "Learning rate of both modes (thesis: 0.1)";
  parameter Real Ts(unit="s") = 1e-3 "Online mode: sample period of the weight updates";
  parameter Real W1_start(unit="1") = 0.5 "Initial value of every hidden-layer weight (Appendix D)";
  parameter Real b1_start(unit="1") = -0.3 "Initial value of every hidden-layer bias (Appendix D)";
  parameter Real W2_start(unit="1") = 0.2 "Initial value of every output-layer weight (Appendix D)";
  parameter Real b2_start(unit="1") = -1 "Initial value of every output-layer bias (Appendix D)";
  Interfaces.RealInput x[2] "Network input";
  Interfaces.RealInput e[2] "Teaching signal, target minus output";
  Interfaces.RealOutput y[2] "Output of the selected network";
  Interfaces.RealOutput E "Performance index e'e (eq 4.4)";
  PerceptronThesis thesis(N=N, alpha=alpha, W1_start=W1_start, b1_start=b1_start, W2_start=W2_start,
    b2_start=b2_start) "Thesis-mode network";
  PerceptronOnline online(Ts=Ts, alpha=alpha, W1_start=W1_start, b1_start=b1_start, W2_start=W2_start,
    b2_start=b2_start) "Online-mode network (learns in either mode; acts only in mode 2)";
equation
  thesis.x = x;
  thesis.e = e;
  online.x = x;
  online.e = e;
  y = if learningMode == 1 then thesis.y else online.y;
  E = e*e;
end Perceptron;
