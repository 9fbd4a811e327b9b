within ArmTracking.Units;
type Mass = Real(unit="kg") "Mass [kg]";
