within ArmTracking.CoSimulation;
model CTCControllerMeasured
  "Co-simulation computed-torque controller in the thesis's form (eq 3.9): inputs the measured joint angles, speeds and accelerations q, qd, qdd; outputs the rotor torques. The plant's qdd depends directly on these torques, so coupling this FMU with ArmPlant closes an algebraic loop across FMUs: it needs a master that repeats each communication step until the coupled values agree (pyharness.cosim, method \"iterative\"); a fixed-step master with a one-step delay diverges"
  parameter Units.Length ctrl_a1 = 0.25 "Computed-torque controller's copy of a1";
  parameter Units.Length ctrl_a2 = 0.15 "Computed-torque controller's copy of a2";
  parameter Units.Mass ctrl_m1 = 1.95 "Computed-torque controller's copy of m1";
  parameter Units.Mass ctrl_m2 = 0.93 "Computed-torque controller's copy of m2";
  parameter Units.Inertia ctrl_I1 = 0.098 "Computed-torque controller's copy of I1";
  parameter Units.Inertia ctrl_I2 = 0.098 "Computed-torque controller's copy of I2";
  parameter Units.Acceleration ctrl_g = 9.81 "Computed-torque controller's copy of g";
  parameter Units.GearRatio ctrl_r1 = 90 "Computed-torque controller's copy of the shoulder gear ratio";
  parameter Units.GearRatio ctrl_r2 = 220 "Computed-torque controller's copy of the elbow gear ratio";
  input Real q1(unit="rad", start=0) "Measured shoulder joint angle";
  input Real q2(unit="rad", start=0) "Measured elbow joint angle";
  input Real qd1(unit="rad/s", start=0) "Measured shoulder joint speed";
  input Real qd2(unit="rad/s", start=0) "Measured elbow joint speed";
  input Real qdd1(unit="rad/s2", start=0) "Measured shoulder joint acceleration";
  input Real qdd2(unit="rad/s2", start=0) "Measured elbow joint acceleration";
  // eq 3.9 is D^(theta) thetaddot + h^(theta, thetadot): the reference-acceleration block with
  // the measured acceleration in place of the reference (motor side: r * joint acceleration)
  ComputedTorqueRefAccel ctc(a1=ctrl_a1, a2=ctrl_a2, m1=ctrl_m1, m2=ctrl_m2, I1=ctrl_I1, I2=ctrl_I2, g=ctrl_g,
    r1=ctrl_r1, r2=ctrl_r2) "Computed torque on the measured acceleration (eq 3.9)";
  output Real tau_ctc1(unit="N.m") "Computed torque to add on the shoulder motor rotor";
  output Real tau_ctc2(unit="N.m") "Computed torque to add on the elbow motor rotor";
equation
  ctc.theta1 = q1;
  ctc.theta2 = q2;
  ctc.theta1dot = qd1;
  ctc.theta2dot = qd2;
  ctc.ddqm1_ref = ctrl_r1*qdd1;
  ctc.ddqm2_ref = ctrl_r2*qdd2;
  tau_ctc1 = ctc.tau1;
  tau_ctc2 = ctc.tau2;
  annotation(experiment(StopTime=10, Interval=1e-3, Tolerance=1e-6));
end CTCControllerMeasured;
