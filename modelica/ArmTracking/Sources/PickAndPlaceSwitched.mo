within ArmTracking.Sources;
block PickAndPlaceSwitched
  "Pick-and-place reference that changes its pattern at switchTime (generalisation after learning, issue 11 point 6): the first pattern before, a second (other amplitude and speed) from then on, both from Functions.pickAndPlace"
  // The second pattern starts at switchTime at its lower level, at rest; switchTime a whole number
  // of the first pattern's periods after its start (and equal offsets) makes the switch continuous.
  parameter Units.Angle offset = 0 "First pattern: lower level (motor angle)";
  parameter Units.Angle amplitude = 10 "First pattern: upper level minus lower level";
  parameter Units.Time startTime = 0 "First pattern: start";
  parameter Units.Time holdTime = 1 "First pattern: hold duration";
  parameter Units.Time moveTime = 1.5 "First pattern: move duration";
  parameter Units.Time blendTime = 0.3 "First pattern: blend duration at each end of a move";
  parameter Units.Time switchTime = 1e10 "Time from which the second pattern is followed (default: never)";
  parameter Units.Angle amplitude2 = 14 "Second pattern: upper level minus lower level (same lower level)";
  parameter Units.Time holdTime2 = 0.8 "Second pattern: hold duration";
  parameter Units.Time moveTime2 = 1.2 "Second pattern: move duration";
  parameter Units.Time blendTime2 = 0.3 "Second pattern: blend duration";
  Interfaces.RealOutput y(unit="rad") "Reference angle";
  Interfaces.RealOutput dy(unit="rad/s") "First time derivative of y";
  Interfaces.RealOutput d2y(unit="rad/s2") "Second time derivative of y";
  Interfaces.RealOutput d3y(unit="rad/s3") "Third time derivative of y";
  Boolean second "true once the second pattern is followed";
  Real p1[4] "First pattern {y, dy, d2y, d3y}";
  Real p2[4] "Second pattern {y, dy, d2y, d3y}";
equation
  second = time >= switchTime;
  p1 = Functions.pickAndPlace(time, offset, amplitude, startTime, holdTime, moveTime, blendTime);
  p2 = Functions.pickAndPlace(time, offset, amplitude2, switchTime, holdTime2, moveTime2, blendTime2);
  y = if second then p2[1] else p1[1];
  dy = if second then p2[2] else p1[2];
  d2y = if second then p2[3] else p1[3];
  d3y = if second then p2[4] else p1[4];
end PickAndPlaceSwitched;
