within ArmTracking.Manipulators.Functions;
function geometricJacobian
  "Geometric Jacobian of the end-effector in the base frame, rows {linear velocity, angular velocity}: column j is {z_(j-1) x (p_n - p_(j-1)), z_(j-1)} for a revolute joint and {z_(j-1), 0} for a prismatic one (standard DH; Siciliano et al., Robotics, 2009, eq 3.30)"
  input Real dh[:, 4] "Denavit-Hartenberg table, rows {theta (rad), d (m), a (m), alpha (rad)}";
  input Integer sigma[size(dh, 1)] "Joint types: 0 revolute, 1 prismatic";
  input Real q[size(dh, 1)] "Joint coordinates (rad or m)";
  output Real J[6, size(dh, 1)] "Jacobian: {v; w} = J qd";
protected
  Integer n = size(dh, 1) "Number of joints";
  Real P[size(dh, 1) + 1, 3] "Origins of frames 0..n in the base frame";
  Real Z[size(dh, 1) + 1, 3] "z axes of frames 0..n in the base frame";
  Real T[4, 4] "Pose of the current frame";
  Real z[3];
  Real v[3];
  Real w[3];
  Real theta;
  Real d;
algorithm
  T := identity(4);
  for k in 1:3 loop
    P[1, k] := 0;
    Z[1, k] := if k == 3 then 1 else 0;
  end for;
  for j in 1:n loop
    if sigma[j] == 0 then
      theta := dh[j, 1] + q[j];
      d := dh[j, 2];
    else
      theta := dh[j, 1];
      d := dh[j, 2] + q[j];
    end if;
    T := T*dhTransform(theta, d, dh[j, 3], dh[j, 4]);
    for k in 1:3 loop
      P[j + 1, k] := T[k, 4];
      Z[j + 1, k] := T[k, 3];
    end for;
  end for;
  for j in 1:n loop
    z := {Z[j, 1], Z[j, 2], Z[j, 3]};
    if sigma[j] == 0 then
      v := cross(z, {P[n + 1, 1] - P[j, 1], P[n + 1, 2] - P[j, 2], P[n + 1, 3] - P[j, 3]});
      w := z;
    else
      v := z;
      w := zeros(3);
    end if;
    for k in 1:3 loop
      J[k, j] := v[k];
      J[k + 3, j] := w[k];
    end for;
  end for;
end geometricJacobian;
