within ArmTracking.Manipulators.Functions;
function cartesianToJoint
  "Joint coordinates, velocities and accelerations of an end-effector motion: the pose Td by Newton iterations on the task rows that mask selects (inverse kinematics, q from q0), then qd = J^-1 vd and qdd = J^-1 (ad - dJ/dt qd) on the same rows"
  input Real dh[:, 4] "Denavit-Hartenberg table, rows {theta (rad), d (m), a (m), alpha (rad)}";
  input Integer sigma[size(dh, 1)] "Joint types: 0 revolute, 1 prismatic";
  input Integer mask[6] "Task rows solved for, {x, y, z, wx, wy, wz} (1: solved); as many as joints";
  input Real Td[4, 4] "Wanted end-effector pose";
  input Real vd[6] "Wanted end-effector velocity {v (m/s), w (rad/s)}";
  input Real ad[6] "Wanted end-effector acceleration {dv/dt, dw/dt}";
  input Real q0[size(dh, 1)] "Initial guess of the Newton iterations";
  input Real tol = 1e-13 "Largest task error accepted (m, rad)";
  input Integer maxIter = 50 "Most Newton iterations";
  output Real y[size(dh, 1), 3] "{q, qd, qdd} per joint";
protected
  Integer n = size(dh, 1) "Number of joints";
  Real q[size(dh, 1)];
  Real T[4, 4];
  Real e[6] "Task error: position, orientation 0.5 (n x nd + s x sd + a x ad) (Siciliano et al. eq 3.85)";
  Real J[6, size(dh, 1)];
  Real A[size(dh, 1), size(dh, 1)];
  Real b[size(dh, 1)];
  Real c[size(dh, 1)];
  Real h[6];
  Real qd[size(dh, 1)];
  Integer r;
  Integer it;
  Real err;
algorithm
  q := q0;
  err := 1;
  it := 0;
  while err > tol and it < maxIter loop
    T := forwardKinematics(dh, sigma, q);
    e[1:3] := Td[1:3, 4] - T[1:3, 4];
    e[4:6] := 0.5*(cross(T[1:3, 1], Td[1:3, 1]) + cross(T[1:3, 2], Td[1:3, 2]) + cross(T[1:3, 3], Td[1:3, 3]));
    J := jacobian(dh, sigma, q);
    r := 0;
    err := 0;
    for k in 1:6 loop
      if mask[k] == 1 then
        r := r + 1;
        assert(r <= n, "cartesianToJoint: mask selects more task rows than there are joints");
        b[r] := e[k];
        err := max(err, abs(e[k]));
        for j in 1:n loop
          A[r, j] := J[k, j];
        end for;
      end if;
    end for;
    assert(r == n, "cartesianToJoint: mask must select as many task rows as there are joints");
    if err > tol then
      q := q + solveLinear(A, b);
    end if;
    it := it + 1;
  end while;
  assert(err <= tol, "cartesianToJoint: the inverse kinematics did not converge (pose out of reach or too far from q0)");
  J := jacobian(dh, sigma, q);
  r := 0;
  for k in 1:6 loop
    if mask[k] == 1 then
      r := r + 1;
      b[r] := vd[k];
      for j in 1:n loop
        A[r, j] := J[k, j];
      end for;
    end if;
  end for;
  qd := solveLinear(A, b);
  h := jacobianDotQd(dh, sigma, q, qd);
  r := 0;
  for k in 1:6 loop
    if mask[k] == 1 then
      r := r + 1;
      c[r] := ad[k] - h[k];
    end if;
  end for;
  y[:, 1] := q;
  y[:, 2] := qd;
  y[:, 3] := solveLinear(A, c);
end cartesianToJoint;
