within ArmTracking.Neural;
block Perceptron
  "Two-layer perceptron 2-3-2 with a learning-mode switch: 1 = thesis mode, 2 = online mode (steepest descent), 3 = thesis mode, 4 = online mode (Levenberg-Marquardt); the mode selects the output, the unused networks are carried idle"
  parameter Integer learningMode = 1 "1: thesis (weights reset at every evaluation, N steepest-descent iterations on the present error); 2: online (weights persist, one steepest-descent step every Ts); 3: as 1 with N Levenberg-Marquardt trials; 4: as 2 with one Levenberg-Marquardt trial every Ts [1]";
  parameter Integer N = 39 "Thesis modes: iterations per evaluation (Appendix D: 39 OTC, 40 FEL) [1]";
  parameter Real alpha(unit="1") = 0.1 "Learning rate of the steepest-descent modes (thesis: 0.1)";
  parameter Real Ts(unit="s") = 1e-3 "Online modes: sample period of the weight updates";
  parameter Real lmMu0Thesis(unit="1") = 0.01 "Mode 3: damping of the first Levenberg-Marquardt trial of every evaluation";
  parameter Real lmMuMinOnline(unit="1") = 10 "Mode 4: initial value and lower bound of the damping mu";
  parameter Real lmBeta(unit="1") = 10 "Modes 3, 4: mu is divided by lmBeta after a successful trial, multiplied after a failed one";
  parameter Real W1_start(unit="1") = 0.5 "Initial value of every hidden-layer weight (Appendix D)";
  parameter Real b1_start(unit="1") = -0.3 "Initial value of every hidden-layer bias (Appendix D)";
  parameter Real W2_start(unit="1") = 0.2 "Initial value of every output-layer weight (Appendix D)";
  parameter Real b2_start(unit="1") = -1 "Initial value of every output-layer bias (Appendix D)";
  Interfaces.RealInput x[2] "Network input";
  Interfaces.RealInput e[2] "Teaching signal, target minus output";
  Interfaces.RealOutput y[2] "Output of the selected network";
  Interfaces.RealOutput E "Performance index e'e (eq 4.4)";
  PerceptronThesis thesis(N=if learningMode == 1 then N else 0, alpha=alpha, W1_start=W1_start,
    b1_start=b1_start, W2_start=W2_start, b2_start=b2_start) "Thesis-mode network (no iterations unless mode 1)";
  PerceptronOnline online(Ts=Ts, alpha=alpha, W1_start=W1_start, b1_start=b1_start, W2_start=W2_start,
    b2_start=b2_start) "Online-mode network (learns in every mode; acts only in mode 2)";
  PerceptronLMThesis thesisLM(N=if learningMode == 3 then N else 0, mu0=lmMu0Thesis, beta=lmBeta,
    W1_start=W1_start, b1_start=b1_start, W2_start=W2_start, b2_start=b2_start)
    "Thesis-mode Levenberg-Marquardt network (no trials unless mode 3)";
  PerceptronLMOnline onlineLM(Ts=Ts, enabled=learningMode == 4, mu0=lmMuMinOnline, muMin=lmMuMinOnline,
    beta=lmBeta, W1_start=W1_start, b1_start=b1_start, W2_start=W2_start, b2_start=b2_start)
    "Online Levenberg-Marquardt network (learns only in mode 4)";
equation
  thesis.x = x;
  thesis.e = e;
  online.x = x;
  online.e = e;
  thesisLM.x = x;
  thesisLM.e = e;
  onlineLM.x = x;
  onlineLM.e = e;
  y = if learningMode == 1 then thesis.y elseif learningMode == 2 then online.y
    elseif learningMode == 3 then thesisLM.y else onlineLM.y;
  E = e*e;
end Perceptron;
