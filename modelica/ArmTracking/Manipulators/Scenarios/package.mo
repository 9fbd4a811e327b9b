within ArmTracking.Manipulators;
package Scenarios "Joint-space pick-and-place of the PUMA 560 and the SCARA under PD per joint and under computed torque (one model each, exported as FMUs)"
  annotation(Documentation(info="<html>
<p>Every joint holds, moves, holds and moves back (ArmTracking.Functions.pickAndPlace per joint:
levels ref_offset and ref_offset + ref_amplitude, common timing ref_holdTime, ref_moveTime,
ref_blendTime; period 5 s). The robots start at rest on ref_offset. Coulomb friction of the
plant is switched off (Tc = 0: a discontinuity at qd = 0 that the integrators are not asked to
resolve); viscous friction and armature inertia stay in. PD gains: one design per joint,
Kp_j = J_j wn^2, Kd_j = 2 zeta wn J_j with J_j = M_jj(ref_offset), wn = 20 rad/s, zeta = 1
(Controllers.JointPD). Computed torque: Kp = wn^2, Kd = 2 zeta wn on every joint, the
controller's parameter copy the nominal robot. Structured case (scenarios puma560_ctc_structured and
scara_ctc_structured): the plant is the robot with its link masses times plant_mass_ratio and its
lengths (DH d and a, centres of mass) times plant_length_ratio, the inertias times
plant_mass_ratio plant_length_ratio^2 (a body scaled geometrically), the ratios of Table 3.1's link 2
(accurate over inaccurate: 1.2/0.93 and 0.30/0.15); the controller keeps the nominal copy. Unstructured case: a step
dist_tau on every joint at dist_startTime (zero by default; puma560_ctc_unstructured sets 2.5 N.m on
joints 1-3 and 0.25 N.m on the wrist at 3 s, scara_ctc_unstructured 2.5, 2, 2 N, 0.25 N.m); the output
tau is the controller's torque, tau_d the disturbance.</p>
</html>"));
end Scenarios;
