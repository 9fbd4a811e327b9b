within ArmTracking.Manipulators;
package Controllers "Joint-space controllers for n joints, sizes from parameters: PD per joint, computed torque and the joint motors' feed-forward"
end Controllers;
