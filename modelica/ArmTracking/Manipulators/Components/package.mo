within ArmTracking.Manipulators;
package Components "The serial manipulator of n joints driven by joint torques, and the armature circuits of its joint motors"
end Components;
