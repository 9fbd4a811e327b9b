within ArmTracking.Components;
model DCMotor
  "Permanent-magnet armature-controlled DC motor (section 2.5, Appendix A): L di/dt + R i = V - Kb w, Jm dw/dt + Bm w = Km i + flange.tau"
  parameter Units.Resistance R = 3.5 "Armature resistance (thesis fig 2.8 / Table 3.1 'inaccurate')";
  parameter Units.Inductance L = 1.3e-3 "Armature inductance";
  parameter Units.BackEMFConstant Kb = 0.047 "Back-EMF constant (V_b = Kb*w, eq A.3)";
  parameter Units.TorqueConstant Km = 0.047 "Torque constant (tau_m = Km*i, eq A.2)";
  parameter Units.Inertia Jm = 3.3e-6 "Rotor inertia";
  parameter Units.RotationalDampingConstant Bm = 1e-4 "Rotor viscous damping";
  parameter Units.Angle phi_start = 0 "Start value of the rotor angle (used when theta_m(fixed=true))";
  parameter Units.AngularVelocity w_start = 0 "Start value of the rotor speed (used when w_m(fixed=true))";
  parameter Units.Current i_start = 0 "Initial armature current";
  Interfaces.RealInput v(unit="V") "Armature voltage V(t)";
  Interfaces.Flange flange "Rotor flange (load side torque, e.g. from a gear, enters here)";
  Interfaces.RealOutput theta_m(unit="rad", start=phi_start, fixed=false)
    "Rotor angle (not fixed by default: set theta_m(fixed=true) when nothing rigid is attached)";
  Interfaces.RealOutput w_m(unit="rad/s", start=w_start, fixed=false)
    "Rotor angular velocity (not fixed by default: set w_m(fixed=true) when nothing rigid is attached)";
  Interfaces.RealOutput i_a(unit="A", start=i_start, fixed=true) "Armature current";
  Interfaces.RealOutput tau_m(unit="N.m") "Electromagnetic torque Km*i_a";
  Units.Voltage v_b "Back-EMF voltage Kb*w_m";
equation
  v_b = Kb*w_m;
  L*der(i_a) + R*i_a = v - v_b;
  tau_m = Km*i_a;
  theta_m = flange.phi;
  der(theta_m) = w_m;
  Jm*der(w_m) + Bm*w_m = tau_m + flange.tau;
end DCMotor;
