within ArmTracking.Units;
type GearRatio = Real(final quantity="TransmissionRatio", final unit="1", displayUnit="1") "Gear reduction ratio (motor angle / joint angle) [1]";
