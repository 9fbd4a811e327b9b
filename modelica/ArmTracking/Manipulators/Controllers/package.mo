within ArmTracking.Manipulators;
package Controllers "Joint-space controllers for n joints, sizes from parameters: PD per joint, computed torque, the joint motors' feed-forward and the perceptron of the OTC and FEL"
end Controllers;
