within ArmTracking.Units;
type AngularVelocity = Real(final quantity="AngularVelocity", final unit="rad/s", displayUnit="rad/s") "Angular velocity [rad/s]";
