within ArmTracking.Controllers;
block FeedForward
  "Feed-forward controller F(s) = 1/G(s), the inverse of the motor transfer function 2.30, fed with the reference's 1st-3rd derivatives (section 3.2, eq 3.10)"
  parameter Units.Resistance R = 3.5 "Controller's copy of the armature resistance";
  parameter Units.Inductance L = 1.3e-3 "Controller's copy of the armature inductance";
  parameter Units.BackEMFConstant Kb = 0.047 "Controller's copy of the back-EMF constant";
  parameter Units.TorqueConstant Km = 0.047 "Controller's copy of the torque constant";
  parameter Units.Inertia Jm = 3.3e-6 "Controller's copy of the rotor inertia";
  parameter Units.RotationalDampingConstant Bm = 1e-4 "Controller's copy of the rotor damping";
  Interfaces.RealInput dref(unit="rad/s") "First derivative of the reference motor angle";
  Interfaces.RealInput d2ref(unit="rad/s2") "Second derivative of the reference motor angle";
  Interfaces.RealInput d3ref(unit="rad/s3") "Third derivative of the reference motor angle";
  Interfaces.RealOutput u(unit="V") "Feed-forward voltage";
equation
  // 1/G(s) = ((L s + R)(Jm s^2 + Bm s) + Kb Km s)/Km
  //        = (L Jm s^3 + (L Bm + R Jm) s^2 + (R Bm + Kb Km) s)/Km
  u = (L*Jm/Km)*d3ref + ((L*Bm + R*Jm)/Km)*d2ref + ((R*Bm + Kb*Km)/Km)*dref;
end FeedForward;
