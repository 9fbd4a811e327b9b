model DoublePendulum "implicit mechanics M(q)*der(qd) + h(q,qd) = tau, 2x2 M"
  parameter Real m1 = 1, m2 = 0.5, l1 = 1, l2 = 0.7, g = 9.81;
  parameter Real b = 0.1 "joint damping";
  Real q[2](start = {0.5, -0.3}, each fixed = true);
  Real qd[2](start = {0, 0.2}, each fixed = true);
  Real M[2,2];
  Real h[2];
  Real tau[2];
equation
  der(q) = qd;
  M[1,1] = (m1 + m2)*l1^2;
  M[1,2] = m2*l1*l2*cos(q[1] - q[2]);
  M[2,1] = M[1,2];
  M[2,2] = m2*l2^2;
  h[1] = m2*l1*l2*sin(q[1] - q[2])*qd[2]^2 + (m1 + m2)*g*l1*sin(q[1]);
  h[2] = -m2*l1*l2*sin(q[1] - q[2])*qd[1]^2 + m2*g*l2*sin(q[2]);
  tau = -b*qd;
  M*der(qd) + h = tau;
  annotation(experiment(StopTime = 3));
end DoublePendulum;
