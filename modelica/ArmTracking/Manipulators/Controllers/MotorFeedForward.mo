within ArmTracking.Manipulators.Controllers;
block MotorFeedForward
  "Feed-forward of n joint motors, F(s) = 1/G(s) per motor (section 3.2, eq 3.10): the inverse of the armature-controlled motor and its rotor, v = (L Jm d3 + (L B + R Jm) d2 + (R B + K^2) d1)/K applied to the motor angle G q_ref"
  parameter Integer n(min=1) "Number of joints";
  parameter Real R[n](each unit="Ohm") "Controller's copy of the armature resistances";
  parameter Real L[n](each unit="H") "Controller's copy of the armature inductances";
  parameter Real K[n](each unit="N.m/A") "Controller's copy of the motor constants Kb = Km";
  parameter Real Jm[n](each unit="kg.m2") "Controller's copy of the rotor inertias";
  parameter Real B[n](each unit="N.m.s/rad") "Controller's copy of the rotors' viscous friction";
  parameter Real G[n](each unit="1") "Gear ratios (motor speed / joint speed)";
  ArmTracking.Interfaces.RealInput qd_ref[n] "Reference joint velocities";
  ArmTracking.Interfaces.RealInput qdd_ref[n] "Reference joint accelerations";
  ArmTracking.Interfaces.RealInput qddd_ref[n] "Reference joint jerks";
  ArmTracking.Interfaces.RealOutput v[n] "Feed-forward voltages (V)";
equation
  v = G .* ((L .* Jm ./ K) .* qddd_ref + ((L .* B + R .* Jm) ./ K) .* qdd_ref + ((R .* B + K .* K) ./ K) .* qd_ref);
end MotorFeedForward;
