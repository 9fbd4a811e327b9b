within ArmTracking.Units;
type Inductance = Real(unit="H") "Inductance [H]";
