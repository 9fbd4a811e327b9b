within ArmTracking.Units;
type Current = Real(unit="A") "Electrical current [A]";
