within ArmTracking.Neural;
block PerceptronLMThesis
  "Thesis mode with Levenberg-Marquardt (learningMode = 3): at every evaluation the weights restart from their initial values and make N Levenberg-Marquardt trials towards the target y(initial weights) + e"
  parameter Integer N = 40 "Levenberg-Marquardt trials per evaluation (0: the untrained network) [1]";
  parameter Real mu0(unit="1") = 0.01 "Damping of the first trial of every evaluation";
  parameter Real beta(unit="1") = 10 "mu is divided by beta after a successful trial, multiplied after a failed one";
  parameter Real muMin(unit="1") = 1e-6 "Lower bound of mu";
  parameter Real muMax(unit="1") = 1e10 "Upper bound of mu";
  parameter Real W1_start(unit="1") = 0.5 "Initial value of every hidden-layer weight (Appendix D)";
  parameter Real b1_start(unit="1") = -0.3 "Initial value of every hidden-layer bias (Appendix D)";
  parameter Real W2_start(unit="1") = 0.2 "Initial value of every output-layer weight (Appendix D)";
  parameter Real b2_start(unit="1") = -1 "Initial value of every output-layer bias (Appendix D)";
  Interfaces.RealInput x[2] "Network input (OTC: joint angles; FEL: desired motor angles)";
  Interfaces.RealInput e[2] "Teaching signal (OTC: PD + FFC outputs; FEL: PD outputs)";
  Interfaces.RealOutput y[2] "Network output (OTC: torques; FEL: voltages)";
equation
  y = Functions.thesisOutputLM(x, e, N, mu0, beta, muMin, muMax, W1_start, b1_start, W2_start, b2_start);
end PerceptronLMThesis;
