within ArmTracking.Neural;
block PerceptronLM
  "Two-layer perceptron 2-3-2 trained by Levenberg-Marquardt, with a mode switch: thesis mode (PerceptronLMThesis) or online mode (PerceptronLMOnline); the unused network is carried idle"
  parameter Boolean online = false "false: thesis mode (weights reset at every evaluation, N trials towards y(initial weights) + e); true: online mode (weights persist, one trial every Ts)";
  parameter Integer N = 40 "Thesis mode: Levenberg-Marquardt trials per evaluation [1]";
  parameter Real Ts(unit="s") = 0.02 "Online mode: sample period of the weight updates";
  parameter Real mu0Thesis(unit="1") = 0.01 "Thesis mode: damping of the first trial of every evaluation";
  parameter Real muMinOnline(unit="1") = 10 "Online mode: initial value and lower bound of the damping mu";
  parameter Real beta(unit="1") = 10 "mu is divided by beta after a successful trial, multiplied after a failed one";
  parameter Real W1_start(unit="1") = 0.5 "Initial value of every hidden-layer weight (Appendix D)";
  parameter Real b1_start(unit="1") = -0.3 "Initial value of every hidden-layer bias (Appendix D)";
  parameter Real W2_start(unit="1") = 0.2 "Initial value of every output-layer weight (Appendix D)";
  parameter Real b2_start(unit="1") = -1 "Initial value of every output-layer bias (Appendix D)";
  Interfaces.RealInput x[2] "Network input";
  Interfaces.RealInput e[2] "Teaching signal, target minus output";
  Interfaces.RealOutput y[2] "Output of the selected network";
  Interfaces.RealOutput E "Performance index e'e (eq 4.4)";
  PerceptronLMThesis thesisLM(N=if online then 0 else N, mu0=mu0Thesis, beta=beta,
    W1_start=W1_start, b1_start=b1_start, W2_start=W2_start, b2_start=b2_start)
    "Thesis-mode network (no trials in online mode)";
  PerceptronLMOnline onlineLM(Ts=Ts, enabled=online, mu0=muMinOnline, muMin=muMinOnline,
    beta=beta, W1_start=W1_start, b1_start=b1_start, W2_start=W2_start, b2_start=b2_start)
    "Online network (learns only in online mode)";
equation
  thesisLM.x = x;
  thesisLM.e = e;
  onlineLM.x = x;
  onlineLM.e = e;
  y = if online then onlineLM.y else thesisLM.y;
  E = e*e;
end PerceptronLM;
