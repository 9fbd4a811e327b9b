package PassedEvents "time events a Co-Simulation step may pass (quiet ones) and those it must not"
  model Mixed "quiet 1 ms samples that read a state; time events that change a derivative, a state, and a derivative only after the event"
    Real x(start = 1, fixed = true) "exp(-t), doubled at t = 0.6005 by reinit";
    Real y(start = 0, fixed = true) "sin(t) + max(t - 0.3005, 0)";
    Real w(start = 0, fixed = true) "max(t - 0.2005, 0)^2 / 2";
    discrete Real xs(start = 1, fixed = true) "x at the last 1 ms tick";
    discrete Integer n(start = 0, fixed = true) "ticks of sample(0, 0.001)";
    discrete Real k(start = 0, fixed = true) "1 from t = 0.3005";
    discrete Real d(start = 0, fixed = true) "1 from t = 0.2005";
  equation
    der(x) = -x;
    der(y) = cos(time) + k;
    // d multiplies time - 0.2005, exactly 0 at d's own event: the derivatives change
    // only after it
    der(w) = d*(time - 0.2005);
    when sample(0, 0.001) then
      n = pre(n) + 1;
      xs = x;
    end when;
    when time >= 0.2005 then
      d = 1;
    end when;
    when time >= 0.3005 then
      k = 1;
    end when;
    when time >= 0.6005 then
      reinit(x, 2*x);
    end when;
    annotation(experiment(StopTime = 1));
  end Mixed;
end PassedEvents;
