within ArmTracking.Manipulators.Functions;
function gravityLoad
  "Gravity load g(q) = rne(q, qd = 0, qdd = 0): the joint torques that hold the arm at rest against gravity"
  input Real dh[:, 4] "Denavit-Hartenberg table, rows {theta (rad), d (m), a (m), alpha (rad)}";
  input Integer sigma[size(dh, 1)] "Joint types: 0 revolute, 1 prismatic";
  input Real m[size(dh, 1)](each unit="kg") "Link masses";
  input Real r[size(dh, 1), 3](each unit="m") "Centre of mass of link j in frame j";
  input Real gravity[3](each unit="m/s2") "Gravity acceleration in the base frame";
  input Real q[size(dh, 1)] "Joint coordinates (rad or m)";
  output Real tau_g[size(dh, 1)] "Gravity torques";
algorithm
  tau_g := rne(dh, sigma, m, r, zeros(size(dh, 1), 6), zeros(size(dh, 1)), zeros(size(dh, 1)),
    zeros(size(dh, 1)), zeros(size(dh, 1), 2), gravity, q, zeros(size(dh, 1)), zeros(size(dh, 1)));
end gravityLoad;
