within ArmTracking.Units;
type AngularAcceleration = Real(unit="rad/s2") "Angular acceleration [rad/s2]";
