within ArmTracking.Units;
type Inertia = Real(final quantity="MomentOfInertia", final unit="kg.m2", displayUnit="kg.m2") "Moment of inertia [kg.m2]";
