within ArmTracking.Manipulators.Examples;
partial model BenchInterface
  "Inputs and outputs of a manipulator test bench: a state (q, qd, qdd) in; rne, M, gravity load, end-effector pose and the free-swing coordinates out"
  parameter Integer n "Number of joints";
  input Real q[n] "Joint coordinates at which the functions are evaluated";
  input Real qd[n] "Joint velocities";
  input Real qdd[n] "Joint accelerations";
  output Real tau[n] "rne(q, qd, qdd): joint torques, armature inertia and friction included";
  output Real M[n, n] "Inertia matrix M(q)";
  output Real tau_g[n] "Gravity load g(q)";
  output Real T[4, 4] "End-effector pose for q";
  output Real q_swing[n] "Joint coordinates of the bench's robot (free swing, or driven by the bench's torques)";
end BenchInterface;
