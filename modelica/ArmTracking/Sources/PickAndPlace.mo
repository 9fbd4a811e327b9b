within ArmTracking.Sources;
block PickAndPlace
  "Periodic pick-and-place reference with hold ('horizontal') and C3 move ('vertical') phases and analytic 1st-3rd derivatives (formula in Functions.pickAndPlace)"
  // Defaults (thesis gives no formula; chosen by us, see README): motor-angle levels 0 and 10 rad
  // (joint 1 moves 10/90 rad = 6.4 deg, joint 2 10/220 rad = 2.6 deg), hold 1 s, move 1.5 s with
  // 0.3 s blends -> cruise 8.33 rad/s, period 5 s (two cycles in the thesis's 10 s window).
  // A PD loop of velocity constant Kp*Km/(R Bm + Kb Km) = 173 1/s then lags a cruise by
  // 8.33/173 = 0.048 rad, the ~0.05 rad 'vertical part' error of figure 3.8.
  parameter Units.Angle offset = 0 "Lower level (motor angle)";
  parameter Units.Angle amplitude = 10 "Upper level minus lower level (motor angle)";
  parameter Units.Time startTime = 0 "Start of the periodic pattern (y = offset before)";
  parameter Units.Time holdTime = 1 "Duration of each hold phase";
  parameter Units.Time moveTime = 1.5 "Duration of each move phase";
  parameter Units.Time blendTime = 0.3 "Blend duration at each end of a move (< moveTime/2)";
  Interfaces.RealOutput y(unit="rad") "Reference angle";
  Interfaces.RealOutput dy(unit="rad/s") "First time derivative of y";
  Interfaces.RealOutput d2y(unit="rad/s2") "Second time derivative of y";
  Interfaces.RealOutput d3y(unit="rad/s3") "Third time derivative of y (jerk, continuous)";
  Real p[4] "{y, dy, d2y, d3y}";
equation
  // Function call: the phase switches generate no events (the profile is C3, none are needed).
  p = Functions.pickAndPlace(time, offset, amplitude, startTime, holdTime, moveTime, blendTime);
  y = p[1];
  dy = p[2];
  d2y = p[3];
  d3y = p[4];
end PickAndPlace;
