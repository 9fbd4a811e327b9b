within ArmTracking.Manipulators;
package Controllers "Joint-space controllers for n joints, sizes from parameters: PD per joint and computed torque"
end Controllers;
