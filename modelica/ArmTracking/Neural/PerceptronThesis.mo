within ArmTracking.Neural;
block PerceptronThesis
  "Thesis mode (learningMode = 1, Appendix D.3/D.4): at every evaluation the weights restart from their initial values and make N steepest-descent steps on the present teaching signal"
  parameter Integer N = 39 "Number of backpropagation iterations per evaluation (Appendix D: 39 OTC, 40 FEL) [1]";
  parameter Real alpha(unit="1") = 0.1 "Learning rate (section 4.4.1: 0.1)";
  parameter Real W1_start(unit="1") = 0.5 "Initial value of every hidden-layer weight (Appendix D)";
  parameter Real b1_start(unit="1") = -0.3 "Initial value of every hidden-layer bias (Appendix D)";
  parameter Real W2_start(unit="1") = 0.2 "Initial value of every output-layer weight (Appendix D)";
  parameter Real b2_start(unit="1") = -1 "Initial value of every output-layer bias (Appendix D)";
  Interfaces.RealInput x[2] "Network input (OTC: joint angles; FEL: desired motor angles)";
  Interfaces.RealInput e[2] "Teaching signal, target minus output (OTC: PD + FFC outputs; FEL: PD outputs)";
  Interfaces.RealOutput y[2] "Network output (OTC: torques; FEL: voltages)";
  Interfaces.RealOutput E "Performance index e'e (eq 4.4)";
equation
  // Appendix D's algorithm (reset, N iterations, forward pass) is the algorithm of
  // Functions.thesisOutput; called from an equation, a form every Modelica front end accepts
  // for a continuous-time algorithm with array outputs.
  y = Functions.thesisOutput(x, e, alpha, N, W1_start, b1_start, W2_start, b2_start);
  E = e*e;
end PerceptronThesis;
