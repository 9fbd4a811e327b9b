within ArmTracking.Units;
type TorqueConstant = Real(unit="N.m/A") "Motor torque constant Km [N.m/A]";
