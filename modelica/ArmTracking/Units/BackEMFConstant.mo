within ArmTracking.Units;
type BackEMFConstant = Real(unit="V.s/rad") "Motor back-EMF constant Kb [V.s/rad]";
