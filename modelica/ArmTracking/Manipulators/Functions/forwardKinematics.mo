within ArmTracking.Manipulators.Functions;
function forwardKinematics
  "Pose T = A_1(q_1) A_2(q_2) ... A_n(q_n) of the last link's frame in the base frame (standard DH)"
  input Real dh[:, 4] "Denavit-Hartenberg table, rows {theta (rad), d (m), a (m), alpha (rad)}; theta is the offset of a revolute joint, d that of a prismatic one";
  input Integer sigma[size(dh, 1)] "Joint types: 0 revolute, 1 prismatic";
  input Real q[size(dh, 1)] "Joint coordinates (rad or m)";
  output Real T[4, 4] "Pose of the end-effector frame in the base frame";
protected
  Real theta;
  Real d;
algorithm
  T := identity(4);
  for j in 1:size(dh, 1) loop
    if sigma[j] == 0 then
      theta := dh[j, 1] + q[j];
      d := dh[j, 2];
    else
      theta := dh[j, 1];
      d := dh[j, 2] + q[j];
    end if;
    T := T*dhTransform(theta, d, dh[j, 3], dh[j, 4]);
  end for;
end forwardKinematics;
