within ArmTracking.Manipulators.Robots;
model Puma560
  "Unimation PUMA 560, 6 revolute joints, standard DH, with the kinematic, inertial, motor and friction parameters of roboticstoolbox models.DH.Puma560 (Corke and Armstrong-Helouvry 1994)"
  extends Components.SerialManipulator(
    n = 6,
    dh = [0, 0.67183, 0, 1.5707963267948966;
          0, 0, 0.4318, 0;
          0, 0.15005, 0.0203, -1.5707963267948966;
          0, 0.4318, 0, 1.5707963267948966;
          0, 0, 0, -1.5707963267948966;
          0, 0, 0, 0],
    sigma = {0, 0, 0, 0, 0, 0},
    m = {0, 17.4, 4.8, 0.82, 0.34, 0.09},
    r = [0, 0, 0;
         -0.3638, 0.006, 0.2275;
         -0.0203, -0.0141, 0.070;
         0, 0.019, 0;
         0, 0, 0;
         0, 0, 0.032],
    I = [0, 0.35, 0, 0, 0, 0;
         0.13, 0.524, 0.539, 0, 0, 0;
         0.066, 0.086, 0.0125, 0, 0, 0;
         1.8e-3, 1.3e-3, 1.8e-3, 0, 0, 0;
         0.3e-3, 0.4e-3, 0.3e-3, 0, 0, 0;
         0.15e-3, 0.15e-3, 0.04e-3, 0, 0, 0],
    Jm = {200e-6, 200e-6, 200e-6, 33e-6, 33e-6, 33e-6},
    G = {-62.6111, 107.815, -53.7063, 76.0364, 71.923, 76.686},
    B = {1.48e-3, 0.817e-3, 1.38e-3, 71.2e-6, 82.6e-6, 36.7e-6},
    Tc = [0.395, -0.435;
          0.126, -0.071;
          0.132, -0.105;
          11.2e-3, -16.9e-3;
          9.26e-3, -14.5e-3;
          3.96e-3, -10.5e-3],
    gravity = {0, 0, -9.81});
  annotation(Documentation(info="<html>
<p>Parameters copied from the Robotics Toolbox for Python, <code>roboticstoolbox.models.DH.Puma560</code>
(roboticstoolbox-python 1.5.0, P. Corke), which takes them from P. Corke and B. Armstrong-Helouvry,
&quot;A search for consensus among model parameters reported for the PUMA 560 robot&quot;,
Proc. IEEE Int. Conf. Robotics and Automation, San Diego, 1994, pp. 1608-1613. As in the toolbox,
the shoulder height d1 = 26.45 in = 0.67183 m includes the pedestal, m1 = 0 (link 1 acts only through
its inertia Iyy = 0.35 kg.m2 about the waist axis), the gear ratios of joints 1 and 3 are negative
(only G^2 and |G| enter the dynamics), and friction is that of the motors (viscous B, Coulomb Tc)
referred to the joints.</p>
</html>"));
end Puma560;
