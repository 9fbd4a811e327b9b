within ArmTracking.Sources;
block Step
  "Angle reference step with analytic derivative: ideal step with dy = 0 (riseTime = 0, the Dirac impulse is left out) or a smooth quintic step over riseTime"
  parameter Units.Angle height = 1 "Height of the step";
  parameter Units.Angle offset = 0 "Value before the step";
  parameter Units.Time startTime = 0 "Time of the step";
  parameter Units.Time riseTime = 0
    "0: ideal step, dy = 0 (a PD then differentiates the measurement only); > 0: y = offset + height*(10 tau^3 - 15 tau^4 + 6 tau^5), tau = (time - startTime)/riseTime";
  Interfaces.RealOutput y(unit="rad") "Reference angle";
  Interfaces.RealOutput dy(unit="rad/s") "Time derivative (ideal step: 0 away from the step instant)";
  Real tau "Normalised time of the rise, in [0, 1]";
equation
  // Relations only (no parameter-dependent branch, so riseTime stays a tunable parameter);
  // with riseTime = 0 the middle branch is never active.
  if time < startTime then
    tau = 0;
    dy = 0;
  elseif time < startTime + riseTime then
    tau = (time - startTime)/riseTime;
    dy = height/riseTime*30*tau*tau*(tau - 1)*(tau - 1);
  else
    tau = 1;
    dy = 0;
  end if;
  y = offset + height*tau*tau*tau*(10 - 15*tau + 6*tau*tau);
end Step;
