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
  Integer idx[size(dh, 1)] "Task rows solved for";
  Integer r "Task rows counted";
  Real q[size(dh, 1)];
  Real e[6] "Task error (Functions.poseError)";
  Real A[size(dh, 1), size(dh, 1)] "Jacobian rows solved for";
  Real b[size(dh, 1)];
  Real qd[size(dh, 1)];
  Real h[6] "dJ/dt qd";
  Real err;
algorithm
  assert(sum(mask) == n, "cartesianToJoint: mask must select as many task rows as there are joints");
  // idx[i]: the i-th task row with mask 1
  idx := fill(1, size(dh, 1));
  for i in 1:n loop
    r := 0;
    for k in 1:6 loop
      r := r + mask[k];
      if mask[k] == 1 and r == i then
        idx[i] := k;
      end if;
    end for;
  end for;
  // Newton iterations while the error exceeds tol (the remaining passes do nothing; the pass
  // that finds the error below tol still takes its step, of the error's size)
  q := q0;
  err := 1;
  for it in 1:maxIter loop
    if err > tol then
      e := poseError(Td, forwardKinematics(dh, sigma, q));
      b := selectEntries(e, idx);
      err := max(abs(b));
      A := selectRows(geometricJacobian(dh, sigma, q), idx);
      q := q + solveLinear(A, b);
    end if;
  end for;
  assert(err <= tol, "cartesianToJoint: the inverse kinematics did not converge (pose out of reach or too far from q0)");
  A := selectRows(geometricJacobian(dh, sigma, q), idx);
  qd := solveLinear(A, selectEntries(vd, idx));
  h := jacobianDotQd(dh, sigma, q, qd);
  b := solveLinear(A, selectEntries(ad - h, idx));
  for j in 1:n loop
    y[j, 1] := q[j];
    y[j, 2] := qd[j];
    y[j, 3] := b[j];
  end for;
end cartesianToJoint;
