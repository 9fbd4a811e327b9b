within ArmTracking.Units;
type Inertia = Real(unit="kg.m2") "Moment of inertia [kg.m2]";
