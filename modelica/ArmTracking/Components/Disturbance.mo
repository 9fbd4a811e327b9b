within ArmTracking.Components;
model Disturbance
  "Load / disturbance torque: adds tau_d to the load the flange's driver must supply (flange.tau = tau_d, opposes positive motion)"
  Interfaces.RealInput tau_d(unit="N.m") "Disturbance (load) torque; positive values load a positively driven joint";
  Interfaces.Flange flange "Flange on which the load acts";
equation
  // Connected to a joint beside Arm2DOF and a gear: gear torque = M qdd + h + tau_d,
  // i.e. the disturbance is added to the dynamic joint torque (thesis section 3.2, unstructured case).
  flange.tau = tau_d;
end Disturbance;
