within ArmTracking.Scenarios;
model ArmPDDisturbed
  "Scenario arm_pd_learning's model: ArmPD with the disturbance torques of section 4.4.1"
  extends ArmPD;
  parameter Units.Torque dist_tau1 = 2 "Disturbance torque added to joint 1's load from dist_startTime (section 4.4.1: 2; 0 = no disturbance)";
  parameter Units.Torque dist_tau2 = 2 "Disturbance torque added to joint 2's load from dist_startTime (section 4.4.1: 2; 0 = no disturbance)";
  parameter Units.Time dist_startTime = 5 "Time at which the disturbance torques are switched on";
  Sources.DisturbanceStep distStep1(tau_d=dist_tau1, startTime=dist_startTime) "Joint 1 disturbance torque";
  Sources.DisturbanceStep distStep2(tau_d=dist_tau2, startTime=dist_startTime) "Joint 2 disturbance torque";
  Components.Disturbance dist1 "Adds the disturbance to joint 1's load";
  Components.Disturbance dist2 "Adds the disturbance to joint 2's load";
  output Real tau_d1(unit="N.m") "Disturbance torque on joint 1";
  output Real tau_d2(unit="N.m") "Disturbance torque on joint 2";
equation
  connect(distStep1.tau, dist1.tau_d);
  connect(distStep2.tau, dist2.tau_d);
  connect(dist1.flange, arm.flange_1);
  connect(dist2.flange, arm.flange_2);
  tau_d1 = dist1.tau_d;
  tau_d2 = dist2.tau_d;
  annotation(experiment(StopTime=100, Interval=1e-3, Tolerance=1e-6),
    Documentation(info="<html><p>Scenario arm_pd_learning's model: ArmPD with the disturbance torques of section 4.4.1 added to both joints' loads (the PD baseline of the learning curves, issue 11)</p></html>"));
end ArmPDDisturbed;
