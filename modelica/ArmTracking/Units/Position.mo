within ArmTracking.Units;
type Position = Real(final quantity="Length", final unit="m", displayUnit="m") "Cartesian position [m]";
