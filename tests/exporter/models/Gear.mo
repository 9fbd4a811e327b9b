package Gear "rigid ideal gear: index reduction leaves two states"
  connector Flange
    Real phi;
    flow Real tau;
  end Flange;
  model Inertia
    parameter Real J = 1 "moment of inertia";
    Flange flange_a;
    Flange flange_b;
    Real phi "angle";
    Real w "angular velocity";
  equation
    phi = flange_a.phi;
    phi = flange_b.phi;
    der(phi) = w;
    J*der(w) = flange_a.tau + flange_b.tau;
  end Inertia;
  model IdealGear
    parameter Real r = 10;
    Flange flange_a;
    Flange flange_b;
  equation
    flange_a.phi = r*flange_b.phi;
    0 = r*flange_a.tau + flange_b.tau;
  end IdealGear;
  model ConstTorque
    parameter Real tau0 = 1;
    Flange flange;
  equation
    flange.tau = -tau0;
  end ConstTorque;
  model Geared "torque -> motor inertia -> gear r -> load inertia"
    parameter Real tau0 = 0.5;
    parameter Real r = 10;
    ConstTorque src(tau0 = tau0);
    Inertia motor(J = 0.01);
    IdealGear gear(r = r);
    Inertia load(J = 2, phi(start = 0, fixed = true), w(start = 0, fixed = true));
  equation
    connect(src.flange, motor.flange_a);
    connect(motor.flange_b, gear.flange_a);
    connect(gear.flange_b, load.flange_a);
    annotation(experiment(StopTime = 1));
  end Geared;
  model GearedLoadStart "as Geared, load starts at phi = 0.3, w = 0.5"
    extends Geared(load(phi(start = 0.3), w(start = 0.5)));
  end GearedLoadStart;
end Gear;
