within ArmTracking.Units;
type BackEMFConstant = Real(final quantity="ElectricalTorqueConstant", final unit="V.s/rad", displayUnit="V.s/rad") "Motor back-EMF constant Kb [V.s/rad]";
