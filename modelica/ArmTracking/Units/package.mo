within ArmTracking;
package Units "Physical types (Real with a unit) used by every parameter and variable of ArmTracking"
  annotation(Documentation(info="<html><p>Short type definitions <code>type X = Real(final quantity=\"...\", final unit=\"...\", displayUnit=\"...\")</code>,
as Modelica.Units.SI writes them: the quantity names what is measured (two types of one quantity, such as
<code>Length</code> and <code>Position</code>, may be connected), the unit is the SI unit every value is
in, the display unit what a tool shows by default (degrees for angles, mH for inductances).
The library does not use the Modelica Standard Library, so the SI types it needs are defined here.</p></html>"));
end Units;
