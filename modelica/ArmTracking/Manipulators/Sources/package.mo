within ArmTracking.Manipulators;
package Sources "References for n joints: a pick-and-place on every joint, and a straight Cartesian line through inverse kinematics"
end Sources;
