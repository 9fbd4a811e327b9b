within ArmTracking.Neural;
package Functions "Forward pass and one steepest-descent backpropagation step of the 2-3-2 perceptron (eqs 4.1-4.2, 4.12-4.17)"
end Functions;
