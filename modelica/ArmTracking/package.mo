within;
package ArmTracking
  "Trajectory tracking of a 2-DOF robot arm driven by geared DC motors: PD, computed-torque and feed-forward control (reproduction of the thesis's chapters 2-3)"
  annotation(Documentation(info="<html>
<p>Library layout (MSL style, one class per file): Examples (components tested one at a time),
Scenarios (the thesis's simulations, one model each, exported as FMUs), Components, Controllers,
Sources, Interfaces, Functions, Units. No dependency on the Modelica Standard Library.
See modelica/README.md for the classes, the scenario parameters and outputs, the pick-and-place
formula and the thesis slips handled.</p>
<p>Scenario parameters (top level, propagated by modifiers):
plant_R, plant_L, plant_K (Kb = Km), plant_Jm, plant_Bm, plant_r (motor scenarios) / plant_r1, plant_r2,
plant_a1, plant_a2, plant_m1, plant_m2, plant_I1, plant_I2, plant_g, plant_b1, plant_b2, plant_tauC1,
plant_tauC2, plant_mL, plant_t_payload (arm);
controller copies ctrl_R, ctrl_L, ctrl_K, ctrl_Jm, ctrl_Bm (feed-forward), ctrl_a1, ctrl_a2, ctrl_m1,
ctrl_m2, ctrl_I1, ctrl_I2, ctrl_g, ctrl_r1, ctrl_r2 (computed torque), pd_Kp, pd_Kd;
reference ref_offset, ref_amplitude, ref_startTime, ref_holdTime, ref_moveTime, ref_blendTime;
disturbance dist_tau1, dist_tau2, dist_startTime; steps step_v, step_startTime, load_tau, load_startTime,
ref_height.</p>
<p>Thesis slips handled: Appendix C h11 '+' for '*'; Table 2.1 I33 of link 2 0.980 for 0.0980.</p>
</html>"));
end ArmTracking;
