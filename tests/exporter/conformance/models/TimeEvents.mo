package TimeEvents "time events (MLS 8.5) and sample (3.7.5) near the importer's communication points"
  model SampledGrid "sampled updates and a time event on the communication grid"
    input Real u(start = 0) "set by the importer before each step";
    Real x(start = 1, fixed = true);
    Real w "switched on at exactly t = 0.25 (a time event)";
    discrete Integer n(start = 0, fixed = true) "ticks of sample(0, 0.01)";
    discrete Real yu(start = 0, fixed = true) "sum of the input at the ticks";
    discrete Real yc(start = 0, fixed = true) "sum of a continuous function of time at the ticks";
    discrete Real s(start = 0, fixed = true) "discrete integral of the state x";
  equation
    w = if time >= 0.25 then 1 else 0;
    der(x) = -x + w;
    when sample(0, 0.01) then
      n = pre(n) + 1;
      yu = pre(yu) + u;
      yc = pre(yc) + sin(10*time) + time;
      s = pre(s) + 0.01*x;
    end when;
    annotation(experiment(StopTime = 0.5));
  end SampledGrid;
end TimeEvents;
