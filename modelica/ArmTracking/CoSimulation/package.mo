within ArmTracking;
package CoSimulation "The arm split into a plant and controller models with top-level inputs and outputs, exported as separate Co-Simulation FMUs and coupled by the harness (pyharness.cosim) with a fixed communication step"
  annotation(Documentation(info="<html>
<p>ArmPlant (motors, gears 90:1 and 220:1, arm, disturbance torques; inputs v1, v2, tau_ctc1, tau_ctc2),
PDController (pick-and-place reference, two PDs, optional feed-forward; inputs qm1, qm2, wm1, wm2),
CTCController (computed torque from the measured joint angles and speeds and the reference
acceleration; inputs q1, q2, qd1, qd2, ddqm1_ref, ddqm2_ref), and ArmCTCRefAccel, the single-FMU model
of the same computed-torque variant that the coupled result is compared with (the PD coupling is
compared with Scenarios.ArmPD).</p>
<p>Why the computed torque differs from Controllers.ComputedTorque: that block uses the measured joint
accelerations, which depend algebraically on its own output (the torque acts on the rotor rigidly
coupled to the arm). Across two FMUs this is a direct-feedthrough loop; a fixed-step master can only use
last step's accelerations, a delay that acts like a negative damping of about (d11/r1^2)*h*w^2 on the
shoulder (d11/r1^2 = 12 Jm), more than the PD loop's damping for steps above about 0.5 ms: it diverges.
The variant here uses the reference acceleration for the inertia term (a feed-forward computed torque)
and keeps h(q, qd)/r on the measured state, which has no feedthrough.</p></html>"));
end CoSimulation;
