within ArmTracking.Manipulators.Functions;
function inertiaMatrix
  "Joint-space inertia matrix M(q), armature inertias included: column k is rne(q, qd = 0, qdd = e_k) with gravity zero (Walker and Orin 1982, method 1)"
  input Real dh[:, 4] "Denavit-Hartenberg table, rows {theta (rad), d (m), a (m), alpha (rad)}";
  input Integer sigma[size(dh, 1)] "Joint types: 0 revolute, 1 prismatic";
  input Real m[size(dh, 1)](each unit="kg") "Link masses";
  input Real r[size(dh, 1), 3](each unit="m") "Centre of mass of link j in frame j";
  input Real I[size(dh, 1), 6](each unit="kg.m2") "Inertia of link j about its centre of mass in frame j: {Ixx, Iyy, Izz, Ixy, Iyz, Ixz}";
  input Real Jm[size(dh, 1)](each unit="kg.m2") "Motor (armature) inertias, motor side";
  input Real G[size(dh, 1)](each unit="1") "Gear ratios";
  input Real q[size(dh, 1)] "Joint coordinates (rad or m)";
  output Real M[size(dh, 1), size(dh, 1)] "Inertia matrix";
protected
  Real e[size(dh, 1)] "Unit acceleration of one joint";
  Real col[size(dh, 1)] "One column of M";
algorithm
  M := zeros(size(dh, 1), size(dh, 1));
  e := zeros(size(dh, 1));
  for k in 1:size(dh, 1) loop
    e[k] := 1;
    col := rne(dh, sigma, m, r, I, Jm, G, zeros(size(dh, 1)), zeros(size(dh, 1), 2), zeros(3), q,
      zeros(size(dh, 1)), e);
    for i in 1:size(dh, 1) loop
      M[i, k] := col[i];
    end for;
    e[k] := 0;
  end for;
end inertiaMatrix;
