within ArmTracking.Sources;
block VoltageStep "Voltage step v = offset + height for time >= startTime"
  parameter Units.Voltage height = 1 "Height of the step";
  parameter Units.Voltage offset = 0 "Value before the step";
  parameter Units.Time startTime = 0 "Time of the step";
  Interfaces.RealOutput v(unit="V") "Voltage";
equation
  if time >= startTime then
    v = offset + height;
  else
    v = offset;
  end if;
end VoltageStep;
