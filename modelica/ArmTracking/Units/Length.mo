within ArmTracking.Units;
type Length = Real(final quantity="Length", final unit="m", displayUnit="m") "Length [m]";
