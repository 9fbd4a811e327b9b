within ArmTracking.Units;
type AngularJerk = Real(final quantity="AngularJerk", final unit="rad/s3", displayUnit="rad/s3") "Angular jerk (third derivative of an angle) [rad/s3]";
