within ArmTracking.Examples;
model FeedForwardReference
  "Controllers.FeedForward fed with the pick-and-place reference's 1st-3rd derivatives (eq 3.10 path alone)"
  Sources.PickAndPlace ref "Reference with its defaults";
  Controllers.FeedForward ff "Feed-forward with the nominal motor copy";
  output Real y(unit="rad") "Reference";
  output Real u_ff(unit="V") "Feed-forward voltage";
equation
  connect(ref.dy, ff.dref);
  connect(ref.d2y, ff.d2ref);
  connect(ref.d3y, ff.d3ref);
  y = ref.y;
  u_ff = ff.u;
  annotation(experiment(StopTime=5, Interval=1e-3));
end FeedForwardReference;
