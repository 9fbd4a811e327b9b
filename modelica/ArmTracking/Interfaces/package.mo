within ArmTracking;
package Interfaces "Connectors: causal signal connectors and a 1-D rotational flange"
  annotation(Documentation(info="<html><p>RealInput/RealOutput are short connector classes
(<code>connector RealInput = input Real</code>) as in Modelica.Blocks.Interfaces; Flange is the
rotational flange of Modelica.Mechanics.Rotational (potential <code>phi</code>, flow <code>tau</code>):
<code>tau</code> is the torque acting on the component that owns the flange, positive in the
positive direction of <code>phi</code>, and the flow torques of a connection set sum to zero.</p></html>"));
end Interfaces;
