within ArmTracking.Units;
type AngularVelocity = Real(unit="rad/s") "Angular velocity [rad/s]";
