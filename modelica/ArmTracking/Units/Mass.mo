within ArmTracking.Units;
type Mass = Real(final quantity="Mass", final unit="kg", displayUnit="kg") "Mass [kg]";
