within ArmTracking.Controllers;
block PD
  "PD position controller on the motor angle error (section 3.1): u = Kp*(ref - theta) + Kd*(dref - w), output in volts"
  parameter Units.ProportionalGain Kp = 9.42 "Proportional gain (Appendix B root-locus design: 0.0345*(s + 273.14))";
  parameter Units.DerivativeGain Kd = 0.0345 "Derivative gain";
  Interfaces.RealInput ref(unit="rad") "Reference motor angle";
  Interfaces.RealInput dref(unit="rad/s")
    "Time derivative of the reference (analytic output of the source, so that no der() of a possibly discontinuous signal is taken)";
  Interfaces.RealInput theta(unit="rad") "Measured motor angle";
  Interfaces.RealInput w(unit="rad/s") "Measured motor angular velocity (d theta/dt)";
  Interfaces.RealOutput u(unit="V") "Controller output voltage";
equation
  u = Kp*(ref - theta) + Kd*(dref - w);
end PD;
