within ArmTracking.Components;
model IdealGear
  "Ideal massless gear r:1 (MSL convention): flange_a.phi = r*flange_b.phi, 0 = r*flange_a.tau + flange_b.tau"
  parameter Units.GearRatio r = 90 "Reduction ratio: motor angle = r * joint angle, joint torque = r * motor torque";
  Interfaces.Flange flange_a "Driving (motor) side";
  Interfaces.Flange flange_b "Driven (load / joint) side";
equation
  flange_a.phi = r*flange_b.phi;
  0 = r*flange_a.tau + flange_b.tau;
end IdealGear;
