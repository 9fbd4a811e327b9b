within ArmTracking.Interfaces;
connector Flange "1-D rotational flange (phi potential, tau flow, MSL sign convention)"
  Real phi(unit="rad") "Absolute rotation angle of the flange";
  flow Real tau(unit="N.m") "Cut torque acting on the component that owns the flange";
end Flange;
