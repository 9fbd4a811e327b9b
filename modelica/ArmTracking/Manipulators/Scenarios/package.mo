within ArmTracking.Manipulators;
package Scenarios "Joint-space pick-and-place of the PUMA 560 and the SCARA under PD per joint, under computed torque and driven by DC motors under CTC + FFC (one model each, exported as FMUs)"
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
<p>CTC + FFC (Puma560CTCFFC, ScaraCTCFFC; the thesis's figures 3.13-3.17 for n joints): every joint is
driven by a DC motor through its gear (Components.JointMotors: the armature circuits; the rotors'
inertia Jm and viscous friction B are the robot's). The motor voltage is PD on the motor angle G q
plus the feed-forward of eq 3.10, the inverse of the motor with its rotor (Controllers.MotorFeedForward);
the computed torque of the links alone, rne(q, qd, qdd_ref) without rotors, is added at the joints
(the thesis adds it on the rotors, the same torque divided by G; it uses the reference acceleration
where the thesis's 2-DOF block differentiates the measured angles: no algebraic loop through rne).
PD gains per motor: the rotor with its back-EMF damping given wn = 100 rad/s, zeta = 1:
Kp = R Jm wn^2/K, Kd = max(0, (2 zeta wn Jm - B - K^2/R) R/K). The motors' electrical constants are
<b>assumed</b> (the toolbox's models carry none): PUMA 560 R = 1.6 Ohm, L = 3.7 mH, K = 0.26 N.m/A on
joints 1-3 and 3.9 Ohm, 1.2 mH, 0.09 N.m/A on the wrist; SCARA R = 1, 1, 2, 2 Ohm, L = 1 mH,
K = 0.1, 0.1, 0.05, 0.05 N.m/A. Structured case (scenarios *_ctc_ffc_structured): the plant's masses
and lengths as in the CTC case, its R, L, K, Jm and B in the ratios of Table 3.1's accurate to
inaccurate motor (4/3.5, 2.4/1.3, 0.053/0.047, 4.2/3.3, 10); the controllers keep the nominal values.
Unstructured case (*_ctc_ffc_unstructured): the disturbance steps of the CTC case.</p>
</html>"));
end Scenarios;
