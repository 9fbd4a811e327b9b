within ArmTracking.Manipulators;
package Components "The serial manipulator of n joints driven by joint torques"
end Components;
