within ArmTracking.Units;
type GearRatio = Real(unit="1") "Gear reduction ratio (motor angle / joint angle) [1]";
