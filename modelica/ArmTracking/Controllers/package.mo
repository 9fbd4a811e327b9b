within ArmTracking;
package Controllers "PD position controller, computed-torque disturbance rejection (eq 3.9, Appendix C), feed-forward (inverse of eq 2.30)"
  annotation(Documentation(info="<html><p>Every controller keeps its own copy of the plant parameters
it relies on, so that the structured-uncertainty case of Table 3.1 can change the plant while the
controllers keep the nominal ('inaccurate') values.</p></html>"));
end Controllers;
