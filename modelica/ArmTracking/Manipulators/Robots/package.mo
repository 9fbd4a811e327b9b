within ArmTracking.Manipulators;
package Robots "Manipulators as parameter sets of SerialManipulator: the PUMA 560, a SCARA and the thesis's planar 2-DOF arm"
end Robots;
