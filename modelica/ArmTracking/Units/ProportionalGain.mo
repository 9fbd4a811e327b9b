within ArmTracking.Units;
type ProportionalGain = Real(unit="V/rad") "Proportional gain of a position controller with voltage output [V/rad]";
