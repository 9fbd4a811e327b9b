within ArmTracking.Manipulators.Controllers;
block JointPD
  "Independent PD control of every joint: tau_j = Kp_j (q_ref_j - q_j) + Kd_j (qd_ref_j - qd_j)"
  parameter Integer n(min=1) "Number of joints";
  parameter Real Kp[n] "Proportional gains (N.m/rad or N/m)";
  parameter Real Kd[n] "Derivative gains (N.m.s/rad or N.s/m)";
  ArmTracking.Interfaces.RealInput q_ref[n] "Reference joint coordinates";
  ArmTracking.Interfaces.RealInput qd_ref[n] "Reference joint velocities (analytic)";
  ArmTracking.Interfaces.RealInput q[n] "Measured joint coordinates";
  ArmTracking.Interfaces.RealInput qd[n] "Measured joint velocities";
  ArmTracking.Interfaces.RealOutput tau[n] "Joint torques (forces)";
equation
  tau = Kp .* (q_ref - q) + Kd .* (qd_ref - qd);
  annotation(Documentation(info="<html>
<p>The gains of the scenarios come from one design per joint: joint j is taken as a rigid inertia
J_j = M_jj(q) at the start pose (armature G_j^2 Jm_j included) and the closed loop
J_j s^2 + Kd_j s + Kp_j is given the natural frequency wn and damping ratio zeta:
Kp_j = J_j wn^2, Kd_j = 2 zeta wn J_j. Coupling, gravity and friction are left to the loop
(they are what PD alone does not compensate).</p>
</html>"));
end JointPD;
