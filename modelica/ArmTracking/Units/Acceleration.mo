within ArmTracking.Units;
type Acceleration = Real(unit="m/s2") "Linear acceleration [m/s2]";
