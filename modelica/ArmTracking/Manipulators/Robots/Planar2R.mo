within ArmTracking.Manipulators.Robots;
model Planar2R
  "The thesis's planar 2-DOF arm (Table 2.1, eqs 2.28-2.29) as a DH manipulator: two revolute joints about z, links along x, centres of mass at mid-link, gravity along -y in the arm's plane"
  parameter Units.Length a1 = 0.25 "Length of link 1, Table 2.1";
  parameter Units.Length a2 = 0.15 "Length of link 2, Table 2.1";
  parameter Units.Mass m1 = 1.95 "Mass of link 1";
  parameter Units.Mass m2 = 0.93 "Mass of link 2";
  parameter Units.Inertia I1 = 0.098 "Inertia I33 of link 1 about its centre of mass";
  parameter Units.Inertia I2 = 0.098 "Inertia I33 of link 2 about its centre of mass (Table 2.1's 0.980 read as 0.0980, as in Arm2DOF)";
  parameter Units.Acceleration g = 9.81 "Gravity acceleration, along -y";
  parameter Units.RotationalDampingConstant b1 = 0 "Viscous friction of joint 1";
  parameter Units.RotationalDampingConstant b2 = 0 "Viscous friction of joint 2";
  extends Components.SerialManipulator(
    n = 2,
    dh = [0, 0, a1, 0; 0, 0, a2, 0],
    sigma = {0, 0},
    m = {m1, m2},
    r = [-a1/2, 0, 0; -a2/2, 0, 0],
    I = [0, 0, I1, 0, 0, 0; 0, 0, I2, 0, 0, 0],
    Jm = {0, 0},
    G = {1, 1},
    B = {b1, b2},
    Tc = [0, 0; 0, 0],
    gravity = {0, -g, 0});
  annotation(Documentation(info="<html>
<p>Frame j sits at the end of link j (standard DH), so the centre of mass of link j is at
{-a_j/2, 0, 0} in frame j; only Izz enters planar motion. With G = 1 and Jm = 0 there is no
armature inertia and B is the joint's viscous friction. Gravity {0, -g, 0}: the thesis's arm
moves in a vertical plane with y up (potential energy m g y, eqs 2.19/2.25).</p>
</html>"));
end Planar2R;
