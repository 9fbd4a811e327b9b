within ArmTracking;
package Units "Physical types (Real with a unit) used by every parameter and variable of ArmTracking"
  annotation(Documentation(info="<html><p>Short type definitions <code>type X = Real(unit=\"...\")</code>.
The library does not use the Modelica Standard Library, so the SI types it needs are defined here.</p></html>"));
end Units;
