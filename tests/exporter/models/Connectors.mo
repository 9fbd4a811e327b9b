package Connectors "flow variables and connect"
  connector Pin
    Real v "potential";
    flow Real i "current";
  end Pin;
  model Resistor
    parameter Real R = 1;
    Pin p;
    Pin n;
    Real v;
    Real i;
  equation
    v = p.v - n.v;
    0 = p.i + n.i;
    i = p.i;
    v = R*i;
  end Resistor;
  model Source "constant voltage"
    parameter Real V = 10;
    Pin p;
    Pin n;
  equation
    p.v - n.v = V;
    0 = p.i + n.i;
  end Source;
  model Ground
    Pin p;
  equation
    p.v = 0;
  end Ground;
  model Network "V - R1 - (R2 || R3) - ground"
    parameter Real V = 10;
    Source src(V = V);
    Resistor r1(R = 2);
    Resistor r2(R = 3);
    Resistor r3(R = 6);
    Ground gnd;
    output Real i1 = r1.i;
    output Real i2 = r2.i;
    output Real i3 = r3.i;
    output Real vmid = r2.p.v;
  equation
    connect(src.p, r1.p);
    connect(r1.n, r2.p);
    connect(r1.n, r3.p);
    connect(r2.n, gnd.p);
    connect(r3.n, gnd.p);
    connect(src.n, gnd.p);
  end Network;

  connector Flange
    Real phi;
    flow Real tau;
  end Flange;
  model Inertia
    parameter Real J = 1;
    parameter Real phi0 = 0;
    Flange flange;
    Real phi(start = phi0, fixed = true);
    Real w(start = 0, fixed = true);
  equation
    phi = flange.phi;
    der(phi) = w;
    J*der(w) = flange.tau;
  end Inertia;
  model Spring
    parameter Real c = 1;
    Flange a;
    Flange b;
    Real tau;
  equation
    tau = c*(b.phi - a.phi);
    a.tau = -tau;
    b.tau = tau;
  end Spring;
  model TwoInertias "J1 - spring - J2, initial twist 1 rad"
    Inertia i1(J = 1, phi0 = 0);
    Inertia i2(J = 2, phi0 = 1);
    Spring s(c = 4);
  equation
    connect(i1.flange, s.a);
    connect(s.b, i2.flange);
    annotation(experiment(StopTime = 3));
  end TwoInertias;
end Connectors;
