within ArmTracking.Units;
type TorqueConstant = Real(final quantity="ElectricalTorqueConstant", final unit="N.m/A", displayUnit="N.m/A") "Motor torque constant Km [N.m/A]";
