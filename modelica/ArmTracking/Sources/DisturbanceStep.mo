within ArmTracking.Sources;
block DisturbanceStep "Constant disturbance torque switched on at startTime (0 before)"
  parameter Units.Torque tau_d = 0 "Disturbance torque after startTime";
  parameter Units.Time startTime = 0 "Time at which the disturbance is switched on";
  Interfaces.RealOutput tau(unit="N.m") "Disturbance torque";
equation
  if time >= startTime then
    tau = tau_d;
  else
    tau = 0;
  end if;
end DisturbanceStep;
