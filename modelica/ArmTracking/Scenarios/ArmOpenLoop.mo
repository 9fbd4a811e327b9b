within ArmTracking.Scenarios;
model ArmOpenLoop
  "Scenario arm_open_loop (figures 2.13-2.17): both motors on 1 V steps, no controller"
  extends PartialArmPlant;
  parameter Units.Voltage step_v = 1 "Voltage step height (both motors)";
  parameter Units.Time step_startTime = 0 "Voltage step time";
  Sources.VoltageStep step(height=step_v, startTime=step_startTime) "Voltage step fed to both motors";
equation
  connect(step.v, motor1.v);
  connect(step.v, motor2.v);
  // No reference and no controller in open loop: these interface outputs are 0.
  qm1_ref = 0;
  qm2_ref = 0;
  u_pd1 = 0;
  u_pd2 = 0;
  annotation(experiment(StopTime=200, Interval=0.01, Tolerance=1e-6),
    Documentation(info="<html><p>Scenario arm_open_loop (figures 2.13-2.17): both motors on 1 V steps, gears 90:1 and 220:1, no controller, 200 s</p></html>"));
end ArmOpenLoop;
