within ArmTracking.Components;
model Inertia "Rigid 1-D rotational inertia with two flanges: J dw/dt = flange_a.tau + flange_b.tau"
  parameter Units.Inertia J = 1 "Moment of inertia";
  parameter Units.Angle phi_start = 0 "Initial angle";
  parameter Units.AngularVelocity w_start = 0 "Initial angular velocity";
  Interfaces.Flange flange_a "Flange a";
  Interfaces.Flange flange_b "Flange b";
  Units.Angle phi(start=phi_start, fixed=true) "Angle";
  Units.AngularVelocity w(start=w_start, fixed=true) "Angular velocity";
equation
  phi = flange_a.phi;
  phi = flange_b.phi;
  der(phi) = w;
  J*der(w) = flange_a.tau + flange_b.tau;
end Inertia;
