within ArmTracking;
package Examples "Components tested one at a time before they are composed in Scenarios (as MSL RobotR3.OneAxis before FullRobot)"
  annotation(Documentation(info="<html><p>MotorNoLoad (expected steady speed Km/(R Bm + Kb Km) = 18.37 rad/s,
current 0.039 A at 1 V), GearedInertia (motor + 50:1 gear + load inertia, same steady speed, slower
transient), ArmFreeSwing (arm alone, no joint torque, falls from horizontal under gravity, energy
conserved), PickAndPlaceReference (the reference source alone), CartesianPathIK (Cartesian path through
inverse kinematics, checked against forward kinematics).</p></html>"));
end Examples;
