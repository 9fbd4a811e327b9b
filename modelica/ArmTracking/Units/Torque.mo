within ArmTracking.Units;
type Torque = Real(unit="N.m") "Torque [N.m]";
