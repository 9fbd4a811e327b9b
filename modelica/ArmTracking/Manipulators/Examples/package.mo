within ArmTracking.Manipulators;
package Examples "Test benches of the manipulators: inverse dynamics, inertia matrix, gravity load and forward kinematics at given states; free swing; the planar instance beside Arm2DOF"
end Examples;
