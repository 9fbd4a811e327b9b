within ArmTracking;
package Sources "Reference and disturbance sources: pick-and-place (with analytic derivatives), Cartesian path through inverse kinematics, steps"
  annotation(Documentation(info="<html><p>Derivative outputs are analytic (no der()), so that the
PD controller and the feed-forward controller get the reference's 1st-3rd derivatives without
numerical differentiation.</p></html>"));
end Sources;
