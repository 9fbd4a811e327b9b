package Events
  model TimeEvent "ramp starting exactly at t0 = 0.5"
    parameter Real t0 = 0.5;
    Real x(start = 0, fixed = true);
    Real u;
  equation
    u = if time >= t0 then 2 else 0;
    der(x) = u;
    annotation(experiment(StopTime = 1));
  end TimeEvent;
  model Sampled "counter incremented at sample(0, 0.1)"
    discrete Integer n(start = 0, fixed = true);
    discrete Real tLast(start = -1, fixed = true);
  equation
    when sample(0, 0.1) then
      n = pre(n) + 1;
      tLast = time;
    end when;
    annotation(experiment(StopTime = 1.05));
  end Sampled;
  model BouncingBall "state event with reinit"
    parameter Real g = 9.81;
    parameter Real e = 0.8;
    parameter Real h0 = 1;
    Real h(start = h0, fixed = true);
    Real v(start = 0, fixed = true);
    discrete Integer bounces(start = 0, fixed = true);
    discrete Real tBounce(start = -1, fixed = true);
  equation
    der(h) = v;
    der(v) = -g;
    when h <= 0 then
      reinit(v, -e*pre(v));
      bounces = pre(bounces) + 1;
      tBounce = time;
    end when;
    annotation(experiment(StopTime = 0.7));
  end BouncingBall;
end Events;
