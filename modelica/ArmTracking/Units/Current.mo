within ArmTracking.Units;
type Current = Real(final quantity="ElectricCurrent", final unit="A", displayUnit="A") "Electrical current [A]";
