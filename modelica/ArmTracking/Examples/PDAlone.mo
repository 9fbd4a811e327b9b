within ArmTracking.Examples;
model PDAlone
  "Controllers.PD alone fed with prescribed signals (ref = 2 sin 3t, dref = 6 cos 3t, theta = t, w = 1 + 0.5 cos t): u = Kp (ref - theta) + Kd (dref - w)"
  Controllers.PD pd "PD with its default gains";
  output Real u(unit="V") "PD output";
equation
  pd.ref = 2*sin(3*time);
  pd.dref = 6*cos(3*time);
  pd.theta = time;
  pd.w = 1 + 0.5*cos(time);
  u = pd.u;
  annotation(experiment(StopTime=2, Interval=1e-3));
end PDAlone;
