within ArmTracking.Manipulators.Components;
model JointMotors
  "Armature circuits of n permanent-magnet DC motors driving the joints through gears (section 2.5 per motor): L_j di_j/dt + R_j i_j = v_j - K_j G_j qd_j, joint torque G_j K_j i_j; the rotors' inertia and friction are the manipulator's Jm and B"
  parameter Integer n(min=1) "Number of joints";
  parameter Real R[n](each unit="Ohm") "Armature resistances";
  parameter Real L[n](each unit="H") "Armature inductances";
  parameter Real K[n](each unit="N.m/A") "Motor constants Kb = Km (V.s/rad = N.m/A)";
  parameter Real G[n](each unit="1") "Gear ratios (motor speed / joint speed)";
  ArmTracking.Interfaces.RealInput v[n] "Armature voltages (V)";
  ArmTracking.Interfaces.RealInput qd[n] "Joint velocities (the rotors turn at G qd)";
  ArmTracking.Interfaces.RealOutput i[n](each unit="A", each start=0, each fixed=true) "Armature currents";
  ArmTracking.Interfaces.RealOutput tau[n] "Motor torques referred to the joints, G K i";
equation
  L .* der(i) + R .* i = v - K .* G .* qd;
  tau = G .* K .* i;
end JointMotors;
