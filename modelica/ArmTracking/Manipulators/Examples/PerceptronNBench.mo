within ArmTracking.Manipulators.Examples;
model PerceptronNBench
  "Test bench of Controllers.PerceptronN: a 6-4-6 network (the PUMA 560's size) and a 2-3-2 network beside the thesis's ArmTracking.Neural.PerceptronThesis, all evaluated at the inputs"
  input Real x[6] "Input of the 6-4-6 network; its first two entries feed the 2-3-2 networks";
  input Real e[6] "Teaching signal of the 6-4-6 network; its first two entries that of the 2-3-2 networks";
  output Real y6[6] "Output of the 6-4-6 network";
  output Real y2[2] "Output of the 2-3-2 PerceptronN";
  output Real y2_thesis[2] "Output of ArmTracking.Neural.PerceptronThesis (2-3-2)";
  Controllers.PerceptronN net6(nIn=6, nOut=6, nHidden=4, N=39) "6-4-6 network";
  Controllers.PerceptronN net2(nIn=2, nOut=2, nHidden=3, N=39) "2-3-2 network";
  ArmTracking.Neural.PerceptronThesis thesis(N=39) "The thesis's 2-DOF network";
equation
  net6.x = x;
  net6.e = e;
  net2.x = x[1:2];
  net2.e = e[1:2];
  thesis.x = x[1:2];
  thesis.e = e[1:2];
  y6 = net6.y;
  y2 = net2.y;
  y2_thesis = thesis.y;
  annotation(experiment(StopTime=1, Interval=1e-2));
end PerceptronNBench;
