within ArmTracking.Examples;
model PickAndPlaceReference "The pick-and-place source alone (defaults of Sources.PickAndPlace)"
  Sources.PickAndPlace ref "Reference";
  output Real y(unit="rad") "Reference";
  output Real dy(unit="rad/s") "1st derivative";
  output Real d2y(unit="rad/s2") "2nd derivative";
  output Real d3y(unit="rad/s3") "3rd derivative";
equation
  y = ref.y;
  dy = ref.dy;
  d2y = ref.d2y;
  d3y = ref.d3y;
  annotation(experiment(StopTime=10, Interval=1e-3));
end PickAndPlaceReference;
