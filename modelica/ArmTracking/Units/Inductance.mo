within ArmTracking.Units;
type Inductance = Real(final quantity="Inductance", final unit="H", displayUnit="mH") "Inductance [H]";
