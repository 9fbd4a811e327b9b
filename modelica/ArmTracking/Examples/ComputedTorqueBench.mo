within ArmTracking.Examples;
model ComputedTorqueBench
  "Controllers.ComputedTorque alone fed with prescribed joint angles theta_k = c_k + A_k sin(w_k t): outputs (D(theta) thetadd + h(theta, thetad))/r"
  parameter Units.Angle c1 = -0.3 "Mean shoulder angle";
  parameter Units.Angle c2 = 0.5 "Mean elbow angle";
  parameter Units.Angle A1 = 0.8 "Shoulder angle amplitude";
  parameter Units.Angle A2 = 0.6 "Elbow angle amplitude";
  parameter Units.AngularVelocity w1 = 2 "Shoulder angle angular frequency";
  parameter Units.AngularVelocity w2 = 3 "Elbow angle angular frequency";
  Controllers.ComputedTorque ctc "Computed torque with the nominal arm copy";
  output Real theta1(unit="rad") "Shoulder angle fed in";
  output Real theta2(unit="rad") "Elbow angle fed in";
  output Real tau1(unit="N.m") "Shoulder motor-side torque";
  output Real tau2(unit="N.m") "Elbow motor-side torque";
equation
  ctc.theta1 = c1 + A1*sin(w1*time);
  ctc.theta2 = c2 + A2*sin(w2*time);
  theta1 = ctc.theta1;
  theta2 = ctc.theta2;
  tau1 = ctc.tau1;
  tau2 = ctc.tau2;
  annotation(experiment(StopTime=4, Interval=1e-3));
end ComputedTorqueBench;
