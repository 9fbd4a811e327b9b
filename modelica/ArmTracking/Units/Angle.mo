within ArmTracking.Units;
type Angle = Real(unit="rad") "Angle [rad]";
