within ArmTracking.Units;
type RotationalDampingConstant = Real(final quantity="RotationalDampingConstant", final unit="N.m.s/rad", displayUnit="N.m.s/rad") "Viscous rotational damping [N.m.s/rad]";
