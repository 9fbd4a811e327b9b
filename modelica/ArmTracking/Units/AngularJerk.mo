within ArmTracking.Units;
type AngularJerk = Real(unit="rad/s3") "Angular jerk (third derivative of an angle) [rad/s3]";
