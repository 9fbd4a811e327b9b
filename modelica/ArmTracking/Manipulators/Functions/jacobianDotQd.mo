within ArmTracking.Manipulators.Functions;
function jacobianDotQd
  "Bias acceleration dJ/dt(q, qd) qd of the end-effector in the base frame, rows {linear, angular} (its acceleration when qdd = 0): the time derivatives of the columns of Functions.geometricJacobian, with dz_(j-1)/dt = w_(j-1) x z_(j-1) and the frame origins' velocities from the base outwards"
  input Real dh[:, 4] "Denavit-Hartenberg table, rows {theta (rad), d (m), a (m), alpha (rad)}";
  input Integer sigma[size(dh, 1)] "Joint types: 0 revolute, 1 prismatic";
  input Real q[size(dh, 1)] "Joint coordinates (rad or m)";
  input Real qd[size(dh, 1)] "Joint velocities";
  output Real a[6] "dJ/dt qd";
protected
  Integer n = size(dh, 1) "Number of joints";
  Real P[size(dh, 1) + 1, 3] "Origins of frames 0..n";
  Real Z[size(dh, 1) + 1, 3] "z axes of frames 0..n";
  Real W[size(dh, 1) + 1, 3] "Angular velocities of frames 0..n";
  Real V[size(dh, 1) + 1, 3] "Velocities of the origins of frames 0..n";
  Real T[4, 4];
  Real z[3];
  Real w[3];
  Real zd[3];
  Real dp[3];
  Real vv[3];
  Real theta;
  Real d;
algorithm
  T := identity(4);
  for k in 1:3 loop
    P[1, k] := 0;
    Z[1, k] := if k == 3 then 1 else 0;
    W[1, k] := 0;
    V[1, k] := 0;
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
    z := {Z[j, 1], Z[j, 2], Z[j, 3]};
    w := {W[j, 1], W[j, 2], W[j, 3]};
    if sigma[j] == 0 then
      w := w + z*qd[j];
    end if;
    dp := {T[1, 4] - P[j, 1], T[2, 4] - P[j, 2], T[3, 4] - P[j, 3]};
    vv := {V[j, 1], V[j, 2], V[j, 3]} + cross(w, dp);
    if sigma[j] <> 0 then
      vv := vv + z*qd[j];
    end if;
    for k in 1:3 loop
      P[j + 1, k] := T[k, 4];
      Z[j + 1, k] := T[k, 3];
      W[j + 1, k] := w[k];
      V[j + 1, k] := vv[k];
    end for;
  end for;
  a := zeros(6);
  for j in 1:n loop
    z := {Z[j, 1], Z[j, 2], Z[j, 3]};
    zd := cross({W[j, 1], W[j, 2], W[j, 3]}, z);
    if sigma[j] == 0 then
      vv := cross(zd, {P[n + 1, 1] - P[j, 1], P[n + 1, 2] - P[j, 2], P[n + 1, 3] - P[j, 3]})
        + cross(z, {V[n + 1, 1] - V[j, 1], V[n + 1, 2] - V[j, 2], V[n + 1, 3] - V[j, 3]});
      a := a + qd[j]*{vv[1], vv[2], vv[3], zd[1], zd[2], zd[3]};
    else
      a := a + qd[j]*{zd[1], zd[2], zd[3], 0, 0, 0};
    end if;
  end for;
end jacobianDotQd;
