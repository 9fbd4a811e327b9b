within ArmTracking.Units;
type Time = Real(final quantity="Time", final unit="s", displayUnit="s") "Time [s]";
