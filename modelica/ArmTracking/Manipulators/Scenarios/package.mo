within ArmTracking.Manipulators;
package Scenarios "Joint-space pick-and-place of the PUMA 560 and the SCARA under PD per joint, under computed torque and, driven by DC motors, under CTC + FFC, OTC and FEL (one model each, exported as FMUs)"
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
<p>OTC and FEL (Puma560OTC, ScaraOTC, Puma560FEL, ScaraFEL; section 4.4 for n joints): the base
Partial&lt;Robot&gt;Motors holds the motor-driven plant, the reference, the PD on the motor angles and the
disturbance; Partial&lt;Robot&gt;CTCFFC adds the computed torque and the feed-forward (Puma560CTCFFC and
ScaraCTCFFC are it with nothing more). The network is Controllers.PerceptronNLearning with n inputs,
nn_nHidden = n + 1 hidden neurons (the thesis's 3 for 2 joints) and n outputs, in the thesis's learning
mode by default (nn_learningMode = 1: weights reset at every evaluation, nn_N = 39 steps for OTC, 40 for
FEL; nn_learningMode = 2: persistent weights, one step every nn_Ts). OTC: input the joint coordinates q,
teaching signal the PD + feed-forward voltage of every motor, output a joint torque added to the
computed torque (the thesis adds it on the rotors: the same torque divided by G). FEL: no computed
torque and no feed-forward; input the reference joint coordinates q_ref (the thesis feeds the desired
motor angles, which through gears of 30-314 reach tens to hundreds of rad here and would saturate every
log-sigmoid), teaching signal the PD voltages, output volts added to the PD outputs.</p>
<p>Starting weights: the thesis's (W1 = 0.5, b1 = -0.3, W2 = 0.2, b2 = -1 everywhere) give the 2-DOF
network an output between -1 and -0.4 before any learning (b2 + 0.2 times the sum of three log-sigmoids), a bias that means a different torque or voltage on every
motor of these robots. Here the output layer starts at zero (W2 = 0, b2 = 0: the network adds nothing at
t = 0, so each controller starts as CTC + FFC, resp. PD alone) and the hidden layer from small
pseudo-random values, W1 and b1 uniform in [-0.5, 0.5) from the Park-Miller generator with seed
123456789 (Functions.uniformWeights, reproducible in any tool and in NumPy). All-zero weights are not
an option for the hidden layer: hidden neurons that start alike receive the same update at every step
and stay alike; with W2 = 0 the first step changes only the output layer (its gradient -2 e a1' is not
zero since a1 &gt; 0), the distinct hidden rows then make the hidden neurons learn apart.</p>
<p>Learning rate: nn_alpha = 0.005, not the thesis's 0.1. In the thesis mode the network amounts to a
gain of about 2 alpha N (1 + |a1|^2) on its teaching signal (8 to 64 at alpha = 0.1 with 7 hidden
neurons), added to the PD loop without delay. On the PUMA 560 with the assumed motors, alpha = 0.1 stops
CVode (ME) at its step limit within 0.2 s in puma560_otc_structured and puma560_fel_structured and
0.02 sends joint 3 out of its range in puma560_otc_structured; 0.005 runs every case in ME and CS.
Baseline: the scenarios *_motor_pd* run the FEL model with nn_learningMode = 2 and nn_alpha = 0, PD
on the motor angles alone on the same plant.</p>
</html>"));
end Scenarios;
