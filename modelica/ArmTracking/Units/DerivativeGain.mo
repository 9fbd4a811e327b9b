within ArmTracking.Units;
type DerivativeGain = Real(final quantity="DerivativeGain", final unit="V.s/rad", displayUnit="V.s/rad") "Derivative gain of a position controller with voltage output [V.s/rad]";
