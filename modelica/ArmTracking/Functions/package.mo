within ArmTracking;
package Functions "Pure functions: pick-and-place profile, forward/inverse kinematics, smooth sign"
  annotation(Documentation(info="<html><p>Relations (<code>&lt;</code>, <code>if</code>) inside these
functions do not generate events. This is intended: the pick-and-place profile is C3 (position,
velocity, acceleration and jerk are continuous), so the integrator can step across its phase
boundaries without an event.</p></html>"));
end Functions;
