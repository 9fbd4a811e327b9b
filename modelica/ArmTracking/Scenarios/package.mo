within ArmTracking;
package Scenarios "The thesis's simulations, one model each, exported as FMUs"
  annotation(Documentation(info="<html>
<p>MotorStep (motor_step), MotorPDStep (motor_pd_step), ArmOpenLoop (arm_open_loop), ArmPD (arm_pd),
ArmCTC (arm_ctc), ArmCTCFFC (arm_ctc_ffc; arm_ctc_ffc_structured = plant_* set to Table 3.1 'accurate':
plant_R=4, plant_L=2.4e-3, plant_K=0.053, plant_Jm=4.2e-6, plant_Bm=1e-3, plant_a1=0.35, plant_a2=0.30,
plant_m1=2.3, plant_m2=1.2, ctrl_* unchanged; arm_ctc_ffc_unstructured = dist_tau1=2.5, dist_tau2=2,
dist_startTime=5).</p>
<p>The uncertainty cases are parameter sets of ArmCTCFFC, not models of their own. The arm
scenarios extend PartialArmPlant (the motors, gears, arm, plant_* parameters and standard
outputs); the network scenarios of chapter 4 (ArmOTC, ArmFEL and their online and
Levenberg-Marquardt forms) extend PartialArmOTC and PartialArmFEL in turn; those two, ArmRCT and ArmNNLewis extend
PartialArmLearning (Table 3.1 plant, disturbance, and the pick-and-place that can switch to an
unseen pattern at ref_switchTime, default never).</p>
<p>Every tunable number is a top-level parameter propagated by modifiers (plant_*, ctrl_*, pd_*, ref_*,
dist_*, step_*, load_*), so that an FMU user can change it with start values.</p></html>"));
end Scenarios;
