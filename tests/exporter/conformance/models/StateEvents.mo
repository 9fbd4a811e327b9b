package StateEvents "state events (MLS 8.5): relations on continuous quantities are event indicators"
  model SineCounter "no continuous states: the only event indicator is sin(2*pi*time) - 0.5"
    constant Real pi = 3.141592653589793;
    discrete Integer nUp(start = 0, fixed = true) "rising crossings of sin(2*pi*time) = 0.5";
    discrete Integer nDown(start = 0, fixed = true) "falling crossings";
    discrete Real tUp(start = -1, fixed = true) "time of the last rising crossing";
    discrete Real tDown(start = -1, fixed = true) "time of the last falling crossing";
  equation
    when sin(2*pi*time) > 0.5 then
      nUp = pre(nUp) + 1;
      tUp = time;
    end when;
    when sin(2*pi*time) < 0.5 then
      nDown = pre(nDown) + 1;
      tDown = time;
    end when;
    annotation(experiment(StopTime = 3));
  end SineCounter;

  model BallUpCrossing "bouncing ball; counts the upward crossings of h = hc"
    parameter Real g = 9.81;
    parameter Real e = 0.9;
    parameter Real h0 = 1;
    parameter Real hc = 0.5;
    Real h(start = h0, fixed = true);
    Real v(start = 0, fixed = true);
    discrete Integer bounces(start = 0, fixed = true);
    discrete Integer nUp(start = 0, fixed = true);
    discrete Real tUp(start = -1, fixed = true);
    discrete Real tBounce(start = -1, fixed = true);
  equation
    der(h) = v;
    der(v) = -g;
    when h <= 0 then
      reinit(v, -e*pre(v));
      bounces = pre(bounces) + 1;
      tBounce = time;
    end when;
    when h > hc then
      nUp = pre(nUp) + 1;
      tUp = time;
    end when;
    annotation(experiment(StopTime = 3));
  end BallUpCrossing;
end StateEvents;
