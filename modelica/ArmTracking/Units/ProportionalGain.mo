within ArmTracking.Units;
type ProportionalGain = Real(final quantity="ProportionalGain", final unit="V/rad", displayUnit="V/rad") "Proportional gain of a position controller with voltage output [V/rad]";
