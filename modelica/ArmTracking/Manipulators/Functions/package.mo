within ArmTracking.Manipulators;
package Functions "Kinematics and dynamics of a serial manipulator from its Denavit-Hartenberg table (loops over the links)"
end Functions;
