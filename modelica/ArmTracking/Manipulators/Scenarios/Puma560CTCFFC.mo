within ArmTracking.Manipulators.Scenarios;
model Puma560CTCFFC
  "Joint-space pick-and-place of the Puma560 driven by DC motors: PD on the motor angles, computed torque of the links and feed-forward of the motors (eq 3.10), the thesis's CTC + FFC for n joints (see the package documentation)"
  extends PartialPuma560CTCFFC;
equation
  tau_nn = zeros(n);
  annotation(experiment(StopTime=5, Interval=1e-3, Tolerance=1e-7));
end Puma560CTCFFC;
