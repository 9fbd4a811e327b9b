within ArmTracking.Manipulators.Sources;
block JointPickAndPlace
  "Pick-and-place reference on every joint (hold, move, hold, move back: ArmTracking.Functions.pickAndPlace per joint, common timing, own levels)"
  parameter Integer n(min=1) "Number of joints";
  parameter Real offset[n] "Level of the first hold, per joint (rad or m)";
  parameter Real amplitude[n] "Second level minus first, per joint (rad or m)";
  parameter Units.Time startTime = 0 "Start of the pattern";
  parameter Units.Time holdTime = 1 "Duration of each hold";
  parameter Units.Time moveTime = 1.5 "Duration of each move";
  parameter Units.Time blendTime = 0.3 "Blend at each end of a move (< moveTime/2)";
  ArmTracking.Interfaces.RealOutput q[n] "Reference joint coordinates";
  ArmTracking.Interfaces.RealOutput qd[n] "First time derivatives";
  ArmTracking.Interfaces.RealOutput qdd[n] "Second time derivatives";
  ArmTracking.Interfaces.RealOutput qddd[n] "Third time derivatives (for the motors' feed-forward)";
protected
  Real p[n, 4] "{y, dy, d2y, d3y} per joint";
equation
  for j in 1:n loop
    p[j, :] = ArmTracking.Functions.pickAndPlace(time, offset[j], amplitude[j], startTime, holdTime,
      moveTime, blendTime);
  end for;
  q = p[:, 1];
  qd = p[:, 2];
  qdd = p[:, 3];
  qddd = p[:, 4];
end JointPickAndPlace;
