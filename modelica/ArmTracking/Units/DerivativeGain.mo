within ArmTracking.Units;
type DerivativeGain = Real(unit="V.s/rad") "Derivative gain of a position controller with voltage output [V.s/rad]";
