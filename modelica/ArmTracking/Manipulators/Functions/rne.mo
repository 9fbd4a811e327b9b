within ArmTracking.Manipulators.Functions;
function rne
  "Inverse dynamics tau = M(q) qdd + C(q, qd) qd + g(q) + friction(qd) by the recursive Newton-Euler algorithm (Luh, Walker and Paul 1980; standard DH, the form of Fu, Gonzalez and Lee, Robotics, 1987, and of roboticstoolbox DHRobot.rne)"
  input Real dh[:, 4] "Denavit-Hartenberg table, rows {theta (rad), d (m), a (m), alpha (rad)}; theta is the offset of a revolute joint, d that of a prismatic one";
  input Integer sigma[size(dh, 1)] "Joint types: 0 revolute, 1 prismatic";
  input Real m[size(dh, 1)](each unit="kg") "Link masses";
  input Real r[size(dh, 1), 3](each unit="m") "Centre of mass of link j in frame j";
  input Real I[size(dh, 1), 6](each unit="kg.m2") "Inertia of link j about its centre of mass in frame j: {Ixx, Iyy, Izz, Ixy, Iyz, Ixz}";
  input Real Jm[size(dh, 1)](each unit="kg.m2") "Motor (armature) inertias, motor side";
  input Real G[size(dh, 1)](each unit="1") "Gear ratios (motor speed / joint speed; the sign is irrelevant here)";
  input Real B[size(dh, 1)](each unit="N.m.s/rad") "Motor viscous friction, motor side";
  input Real Tc[size(dh, 1), 2](each unit="N.m") "Motor Coulomb friction, motor side: {for qd > 0, for qd < 0} (the second is negative)";
  input Real gravity[3](each unit="m/s2") "Gravity acceleration in the base frame";
  input Real q[size(dh, 1)] "Joint coordinates (rad or m)";
  input Real qd[size(dh, 1)] "Joint velocities";
  input Real qdd[size(dh, 1)] "Joint accelerations";
  output Real tau[size(dh, 1)] "Joint torques (forces) at the link side of the gears";
protected
  Integer n = size(dh, 1) "Number of joints";
  Real z[3] = {0, 0, 1} "Axis of joint j in frame j-1";
  Real Rs[size(dh, 1), 3, 3] "Rotation part of A_j (frame j in frame j-1)";
  Real ps[size(dh, 1), 3] "p*_j: origin of frame j from origin of frame j-1, in frame j";
  Real F[size(dh, 1), 3] "Inertial force of link j at its centre of mass, frame j";
  Real Nt[size(dh, 1), 3] "Inertial moment of link j about its centre of mass, frame j";
  Real Rj[3, 3] "Rotation of the current link";
  Real Rt[3, 3] "Its transpose";
  Real Il[3, 3] "Inertia tensor of the current link";
  Real pj[3] "p*_j of the current link";
  Real rj[3] "Centre of mass of the current link";
  Real w[3] "Angular velocity of frame j, in frame j";
  Real wd[3] "Angular acceleration of frame j, in frame j";
  Real vd[3] "Linear acceleration of the origin of frame j (gravity included as an upward base acceleration), in frame j";
  Real vc[3] "Inertial force m_j a_c of the current link (forward recursion), F_j (backward)";
  Real nc[3] "Inertial moment of the current link about its centre of mass";
  Real f[3] "Force exerted on link j by link j-1, frame j";
  Real nm[3] "Moment exerted on link j by link j-1 about the origin of frame j-1, frame j";
  Real theta;
  Real d;
  Real ct;
  Real st;
  Real ca;
  Real sa;
  Real t;
  Real fr "Friction torque of the current joint";
algorithm
  // link rotations and offsets
  for j in 1:n loop
    if sigma[j] == 0 then
      theta := dh[j, 1] + q[j];
      d := dh[j, 2];
    else
      theta := dh[j, 1];
      d := dh[j, 2] + q[j];
    end if;
    ct := cos(theta);
    st := sin(theta);
    ca := cos(dh[j, 4]);
    sa := sin(dh[j, 4]);
    Rj := [ct, -st*ca, st*sa; st, ct*ca, -ct*sa; 0, sa, ca];
    for k in 1:3 loop
      for l in 1:3 loop
        Rs[j, k, l] := Rj[k, l];
      end for;
    end for;
    ps[j, 1] := dh[j, 3];
    ps[j, 2] := d*sa;
    ps[j, 3] := d*ca;
  end for;
  // forward recursion: velocities and accelerations from the base outwards
  w := zeros(3);
  wd := zeros(3);
  vd := -gravity;
  for j in 1:n loop
    Rt := [Rs[j, 1, 1], Rs[j, 2, 1], Rs[j, 3, 1];
           Rs[j, 1, 2], Rs[j, 2, 2], Rs[j, 3, 2];
           Rs[j, 1, 3], Rs[j, 2, 3], Rs[j, 3, 3]];
    pj := {ps[j, 1], ps[j, 2], ps[j, 3]};
    rj := {r[j, 1], r[j, 2], r[j, 3]};
    if sigma[j] == 0 then
      wd := Rt*(wd + z*qdd[j] + cross(w, z*qd[j]));
      w := Rt*(w + z*qd[j]);
      vd := cross(wd, pj) + cross(w, cross(w, pj)) + Rt*vd;
    else
      w := Rt*w;
      wd := Rt*wd;
      vd := Rt*(z*qdd[j] + vd) + cross(wd, pj) + 2*cross(w, Rt*z*qd[j]) + cross(w, cross(w, pj));
    end if;
    Il := [I[j, 1], I[j, 4], I[j, 6]; I[j, 4], I[j, 2], I[j, 5]; I[j, 6], I[j, 5], I[j, 3]];
    vc := m[j]*(cross(wd, rj) + cross(w, cross(w, rj)) + vd);
    nc := Il*wd + cross(w, Il*w);
    for k in 1:3 loop
      F[j, k] := vc[k];
      Nt[j, k] := nc[k];
    end for;
  end for;
  // backward recursion: forces and moments from the tip inwards
  f := zeros(3);
  nm := zeros(3);
  for j in n:-1:1 loop
    // rotation of A_{j+1} (frame j+1 in frame j); none beyond the last link
    if j < n then
      Rj := [Rs[j + 1, 1, 1], Rs[j + 1, 1, 2], Rs[j + 1, 1, 3];
             Rs[j + 1, 2, 1], Rs[j + 1, 2, 2], Rs[j + 1, 2, 3];
             Rs[j + 1, 3, 1], Rs[j + 1, 3, 2], Rs[j + 1, 3, 3]];
    else
      Rj := identity(3);
    end if;
    pj := {ps[j, 1], ps[j, 2], ps[j, 3]};
    rj := {r[j, 1], r[j, 2], r[j, 3]};
    vc := {F[j, 1], F[j, 2], F[j, 3]};
    nc := {Nt[j, 1], Nt[j, 2], Nt[j, 3]};
    nm := Rj*(nm + cross(transpose(Rj)*pj, f)) + cross(pj + rj, vc) + nc;
    f := Rj*f + vc;
    // joint axis z_{j-1} expressed in frame j: the third row of the rotation of A_j
    if sigma[j] == 0 then
      t := nm[1]*Rs[j, 3, 1] + nm[2]*Rs[j, 3, 2] + nm[3]*Rs[j, 3, 3];
    else
      t := f[1]*Rs[j, 3, 1] + f[2]*Rs[j, 3, 2] + f[3]*Rs[j, 3, 3];
    end if;
    if qd[j] > 0 then
      fr := B[j]*abs(G[j])*qd[j] + Tc[j, 1];
    elseif qd[j] < 0 then
      fr := B[j]*abs(G[j])*qd[j] + Tc[j, 2];
    else
      fr := 0;
    end if;
    tau[j] := t + G[j]^2*Jm[j]*qdd[j] + abs(G[j])*fr;
  end for;
end rne;
