within ArmTracking;
package Components "Physical components: DC motor, ideal gear, inertia, 2-DOF arm, torque sources"
  annotation(Documentation(info="<html><p>Each component is usable alone (see ArmTracking.Examples).
Flange sign convention as Modelica.Mechanics.Rotational: <code>flange.tau</code> is the torque acting
on the component through that flange.</p></html>"));
end Components;
