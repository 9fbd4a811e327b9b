within ArmTracking.Units;
type Length = Real(unit="m") "Length [m]";
