within ArmTracking.Components;
model TorqueSource "Ideal torque source driving its flange with tau in the positive direction (flange.tau = -tau)"
  Interfaces.RealInput tau(unit="N.m") "Driving torque";
  Interfaces.Flange flange "Flange on which the torque acts";
equation
  flange.tau = -tau;
end TorqueSource;
