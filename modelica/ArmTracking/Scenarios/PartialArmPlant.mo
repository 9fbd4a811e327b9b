within ArmTracking.Scenarios;
partial model PartialArmPlant
  "The plant every arm scenario drives: two DC motors, their gears and the 2-DOF arm, with the standard outputs"
  parameter Units.Resistance plant_R = 3.5 "Plant: armature resistance (Table 3.1 inaccurate 3.5, accurate 4)";
  parameter Units.Inductance plant_L = 1.3e-3 "Plant: armature inductance (Table 3.1: 1.3e-3 / 2.4e-3)";
  parameter Units.TorqueConstant plant_K = 0.047 "Plant: motor constant Kb = Km = K (Table 3.1: 0.047 / 0.053)";
  parameter Units.Inertia plant_Jm = 3.3e-6 "Plant: rotor inertia (Table 3.1: 3.3e-6 / 4.2e-6)";
  parameter Units.RotationalDampingConstant plant_Bm = 1e-4 "Plant: rotor damping (Table 3.1: 1e-4 / 1e-3)";
  parameter Units.GearRatio plant_r1 = 90 "Plant: shoulder gear ratio";
  parameter Units.GearRatio plant_r2 = 220 "Plant: elbow gear ratio";
  parameter Units.Length plant_a1 = 0.25 "Plant: link 1 length (Table 3.1: 0.25 / 0.35)";
  parameter Units.Length plant_a2 = 0.15 "Plant: link 2 length (Table 3.1: 0.15 / 0.30)";
  parameter Units.Mass plant_m1 = 1.95 "Plant: link 1 mass (Table 3.1: 1.95 / 2.3)";
  parameter Units.Mass plant_m2 = 0.93 "Plant: link 2 mass (Table 3.1: 0.93 / 1.2)";
  parameter Units.Inertia plant_I1 = 0.098 "Plant: link 1 inertia I33 (Table 2.1)";
  parameter Units.Inertia plant_I2 = 0.098 "Plant: link 2 inertia I33 (Table 2.1 prints 0.980, a slip for 0.0980)";
  parameter Units.Acceleration plant_g = 9.81 "Plant: gravity acceleration (along -y)";
  parameter Units.RotationalDampingConstant plant_b1 = 0 "Plant: viscous friction of joint 1 (unmodelled, default 0)";
  parameter Units.RotationalDampingConstant plant_b2 = 0 "Plant: viscous friction of joint 2 (unmodelled, default 0)";
  parameter Units.Torque plant_tauC1 = 0 "Plant: Coulomb friction of joint 1 (smooth tanh, unmodelled, default 0)";
  parameter Units.Torque plant_tauC2 = 0 "Plant: Coulomb friction of joint 2 (smooth tanh, unmodelled, default 0)";
  parameter Units.Mass plant_mL = 0 "Plant: end-effector payload mass (unmodelled, default 0)";
  parameter Units.Time plant_t_payload = 0 "Plant: time from which the payload is carried";
  Components.DCMotor motor1(R=plant_R, L=plant_L, Kb=plant_K, Km=plant_K, Jm=plant_Jm, Bm=plant_Bm) "Shoulder motor";
  Components.DCMotor motor2(R=plant_R, L=plant_L, Kb=plant_K, Km=plant_K, Jm=plant_Jm, Bm=plant_Bm) "Elbow motor";
  Components.IdealGear gear1(r=plant_r1) "Shoulder gear";
  Components.IdealGear gear2(r=plant_r2) "Elbow gear";
  Components.Arm2DOF arm(a1=plant_a1, a2=plant_a2, m1=plant_m1, m2=plant_m2, I1=plant_I1, I2=plant_I2, g=plant_g,
    b1=plant_b1, b2=plant_b2, tauC1=plant_tauC1, tauC2=plant_tauC2, mL=plant_mL, t_payload=plant_t_payload)
    "Arm (initial q = 0, at rest: both links horizontal)";
  output Real q1(unit="rad") "Shoulder joint angle";
  output Real q2(unit="rad") "Elbow joint angle";
  output Real qm1(unit="rad") "Shoulder motor angle";
  output Real qm2(unit="rad") "Elbow motor angle";
  output Real qm1_ref(unit="rad") "Shoulder motor reference angle";
  output Real qm2_ref(unit="rad") "Elbow motor reference angle";
  output Real v1(unit="V") "Shoulder motor voltage";
  output Real v2(unit="V") "Elbow motor voltage";
  output Real u_pd1(unit="V") "Shoulder PD output";
  output Real u_pd2(unit="V") "Elbow PD output";
  output Real tau1(unit="N.m") "Shoulder joint torque of the arm (M qdd + h + friction, row 1)";
  output Real tau2(unit="N.m") "Elbow joint torque of the arm (row 2)";
  output Real x_ee(unit="m") "End-effector x";
  output Real y_ee(unit="m") "End-effector y";
equation
  connect(motor1.flange, gear1.flange_a);
  connect(gear1.flange_b, arm.flange_1);
  connect(motor2.flange, gear2.flange_a);
  connect(gear2.flange_b, arm.flange_2);
  q1 = arm.q1;
  q2 = arm.q2;
  qm1 = motor1.theta_m;
  qm2 = motor2.theta_m;
  v1 = motor1.v;
  v2 = motor2.v;
  tau1 = arm.tau1;
  tau2 = arm.tau2;
  x_ee = arm.x_ee;
  y_ee = arm.y_ee;
  annotation(Documentation(info="<html><p>The plant block the arm scenarios share, as the
Modelica Standard Library builds components from partial interfaces: the <code>plant_*</code>
parameters (Table 3.1 'inaccurate' values and the Table 2.1 arm by default; the scenario files
set others through the parameter sets), the two motors <code>motor1</code>, <code>motor2</code>, the
gears <code>gear1</code> (90:1), <code>gear2</code> (220:1), the arm <code>arm</code> starting at rest
with both links horizontal, and the outputs every arm scenario records.</p>
<p>An extending model drives the motors (<code>motor1.v</code>, <code>motor2.v</code>) and gives the
reference and controller outputs <code>qm1_ref</code>, <code>qm2_ref</code>, <code>u_pd1</code>,
<code>u_pd2</code> (0 in open loop).</p></html>"));
end PartialArmPlant;
