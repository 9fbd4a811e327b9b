within ArmTracking.Units;
type Time = Real(unit="s") "Time [s]";
