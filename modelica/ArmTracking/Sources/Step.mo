within ArmTracking.Sources;
block Step
  "Angle reference step y = offset + height for time >= startTime, with derivative output dy = 0 (the Dirac impulse at the step is left out)"
  parameter Units.Angle height = 1 "Height of the step";
  parameter Units.Angle offset = 0 "Value before the step";
  parameter Units.Time startTime = 0 "Time of the step";
  Interfaces.RealOutput y(unit="rad") "Reference angle";
  Interfaces.RealOutput dy(unit="rad/s") "Time derivative away from the step instant (always 0)";
equation
  if time >= startTime then
    y = offset + height;
  else
    y = offset;
  end if;
  dy = 0;
end Step;
