within ArmTracking;
package Manipulators
  "Serial manipulators of n joints from a Denavit-Hartenberg table: inverse dynamics by the recursive Newton-Euler algorithm, inertia matrix and bias torques from it, forward dynamics M(q) qdd + h(q, qd) = tau; the PUMA 560, a SCARA and the thesis's planar arm as instances"
  annotation(Documentation(info="<html>
<p>Conventions are those of the Robotics Toolbox for Python (P. Corke, roboticstoolbox-python 1.5,
<code>DHRobot</code>), so that every function can be checked against it:</p>
<ul>
<li>standard Denavit-Hartenberg parameters, one row {theta, d, a, alpha} per link; A_j =
Rz(theta_j) Tz(d_j) Tx(a_j) Rx(alpha_j); the joint variable q_j is added to theta_j (revolute,
sigma_j = 0) or to d_j (prismatic, sigma_j = 1), so theta_j resp. d_j is the joint offset;</li>
<li>link j's frame is at the distal end of link j; its centre of mass r_j and its inertia tensor
about the centre of mass I_j = {Ixx, Iyy, Izz, Ixy, Iyz, Ixz} are expressed in that frame;</li>
<li>motors referred to the joint: armature inertia G_j^2 Jm_j on the diagonal of M, viscous
friction G_j^2 B_j qd_j and Coulomb friction |G_j| Tc_j (Tc_j[1] for qd_j &gt; 0, Tc_j[2] for
qd_j &lt; 0, zero at rest); the joint torque tau_j is the torque at the link side of the gearbox
(the toolbox's <code>rne</code> includes armature inertia and friction the same way);</li>
<li>gravity is the vector <code>gravity</code> in the base frame (the toolbox's default
{0, 0, -9.81}: along -z of the base).</li>
</ul>
<p>Functions: <code>rne</code> (tau = M qdd + C qd + g + friction), <code>inertiaMatrix</code>
(columns of rne at unit accelerations, zero velocity and gravity), <code>gravityLoad</code>,
<code>forwardKinematics</code>. Components: <code>SerialManipulator</code>. Robots:
<code>Puma560</code>, <code>Scara</code>, <code>Planar2R</code> (Arm2DOF as a DH manipulator).</p>
</html>"));
end Manipulators;
