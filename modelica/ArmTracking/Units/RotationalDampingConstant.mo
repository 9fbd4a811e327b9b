within ArmTracking.Units;
type RotationalDampingConstant = Real(unit="N.m.s/rad") "Viscous rotational damping [N.m.s/rad]";
