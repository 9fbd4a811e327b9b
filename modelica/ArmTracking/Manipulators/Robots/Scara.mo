within ArmTracking.Manipulators.Robots;
model Scara
  "SCARA, 4 joints (revolute, revolute, prismatic, revolute), standard DH: the kinematics of the Adept Cobra 600 (roboticstoolbox models.DH.Cobra600); link masses, inertias and motors are assumed values (see Documentation)"
  extends Components.SerialManipulator(
    n = 4,
    dh = [0, 0.387, 0.325, 0;
          0, 0, 0.275, 3.141592653589793;
          0, 0, 0, 0;
          0, 0, 0, 0],
    sigma = {0, 0, 1, 0},
    m = {8, 5, 1, 0.5},
    r = [-0.1625, 0, 0;
         -0.1375, 0, 0;
         0, 0, -0.1;
         0, 0, 0],
    I = [0.0064, 0.07362, 0.07362, 0, 0, 0;
         0.004, 0.03351, 0.03351, 0, 0, 0;
         0.003433, 0.003433, 0.0002, 0, 0, 0;
         0.0002, 0.0002, 0.0004, 0, 0, 0],
    Jm = {3e-5, 3e-5, 1e-5, 1e-5},
    G = {80, 50, 314.159, 30},
    B = {1e-4, 1e-4, 2e-5, 5e-5},
    Tc = [0.05, -0.05;
          0.03, -0.03;
          0.005, -0.005;
          0.01, -0.01],
    gravity = {0, 0, -9.81});
  annotation(Documentation(info="<html>
<p>Kinematics: the Adept (Omron) Cobra 600 SCARA as in the Robotics Toolbox for Python,
<code>roboticstoolbox.models.DH.Cobra600</code> (P. Corke): d1 = 0.387 m, a1 = 0.325 m, a2 = 0.275 m,
alpha2 = pi (the quill axis z2 points down, so the prismatic joint 3 moves the tool down), joint 4
rotates the tool about the quill.</p>
<p>Dynamics: <b>assumed values, not a published identification</b>. The toolbox's Cobra600 has no
dynamic parameters, and no published SCARA parameter set with link masses, inertia tensors, centres of
mass and motor/gear data could be found in full and checked: M. T. Das and L. C. Dulger,
&quot;Mathematical modelling, simulation and experimental verification of a SCARA robot&quot;,
Simulation Modelling Practice and Theory 13 (2005) 257-271, models the Serpent 1 SCARA with its
actuators, but its parameter table was not available to copy from, and the other sources seen (the
Cobra600 kinematics, SCARA examples of textbooks and course material) give lengths and at most masses. Links 1 and 2 are solid
cylinders along x (masses 8 and 5 kg, radii 0.04 m, centres of mass at mid-link); the quill (link 3)
is a rod of 1 kg, 0.2 m long and 0.02 m in radius, whose centre of mass lies 0.1 m above the frame at
its lower end; the tool flange (link 4) is a disc of 0.5 kg and radius 0.04 m at the frame origin.
Inertias about the centre of mass: m(3 rad^2 + L^2)/12 about the transverse axes, m rad^2/2 about the
cylinder axis. Motors: Jm = {3e-5, 3e-5, 1e-5, 1e-5} kg.m2, harmonic drives G1 = 80, G2 = 50, G4 = 30,
and a 20 mm-lead ball screw for the quill (G3 = 2 pi/0.02 = 314.159 rad/m); viscous and Coulomb
friction of the motors as B and Tc. Replace them by a published or identified set when one is at hand:
every test builds the toolbox model from these same numbers.</p>
</html>"));
end Scara;
