within ArmTracking.Manipulators.Scenarios;
model ScaraCTCFFC
  "Joint-space pick-and-place of the Scara driven by DC motors: PD on the motor angles, computed torque of the links and feed-forward of the motors (eq 3.10), the thesis's CTC + FFC for n joints (see the package documentation)"
  extends PartialScaraCTCFFC;
equation
  tau_nn = zeros(n);
  annotation(experiment(StopTime=5, Interval=1e-3, Tolerance=1e-7));
end ScaraCTCFFC;
