within ArmTracking.Manipulators.Examples;
model PerceptronNOnlineBench
  "Test bench of Controllers.PerceptronNLearning, 6-7-6 (the PUMA 560's OTC size): the online mode (one step every Ts = 0.1 s) and the thesis mode side by side at the same inputs, with the scenarios' pseudo-random starting weights"
  input Real x[6] "Network input";
  input Real e[6] "Teaching signal";
  output Real y_online[6] "Online network's output";
  output Real y_thesis[6] "Thesis-mode network's output";
  output Real W1[7, 6] "Online network's hidden-layer weights";
  output Real b1[7] "Online network's hidden-layer biases";
  output Real W2[6, 7] "Online network's output-layer weights";
  output Real b2[6] "Online network's output-layer biases";
  Controllers.PerceptronNLearning online(nIn=6, nOut=6, nHidden=7, learningMode=2, Ts=0.1, alpha=0.1)
    "Online mode";
  Controllers.PerceptronNLearning thesis(nIn=6, nOut=6, nHidden=7, learningMode=1, N=39, alpha=0.1)
    "Thesis mode";
equation
  online.x = x;
  online.e = e;
  thesis.x = x;
  thesis.e = e;
  y_online = online.y;
  y_thesis = thesis.y;
  W1 = online.W1;
  b1 = online.b1;
  W2 = online.W2;
  b2 = online.b2;
  annotation(experiment(StopTime=0.35, Interval=1e-2));
end PerceptronNOnlineBench;
