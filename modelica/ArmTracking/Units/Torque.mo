within ArmTracking.Units;
type Torque = Real(final quantity="Torque", final unit="N.m", displayUnit="N.m") "Torque [N.m]";
