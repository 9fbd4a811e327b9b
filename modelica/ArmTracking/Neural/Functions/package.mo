within ArmTracking.Neural;
package Functions "Forward pass of the 2-3-2 perceptron, one steepest-descent backpropagation step (eqs 4.1-4.2, 4.12-4.17) and one Levenberg-Marquardt trial (chapter 5's future work)"
end Functions;
