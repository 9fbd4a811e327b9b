within ArmTracking.Units;
type Position = Real(unit="m") "Cartesian position [m]";
