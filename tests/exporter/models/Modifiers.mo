package Modifiers "Parameters with modifiers, extends, components"
  model Inner
    parameter Real c = 5 "innermost parameter";
    parameter Real d = 1;
  end Inner;
  model Middle
    parameter Real k = 2;
    Inner b(d = 3);
  end Middle;
  model Decay "x' = -a*x"
    parameter Real a = 1 "rate";
    parameter Real x0 = 1;
    Real x(start = x0, fixed = true);
  equation
    der(x) = -a*x;
  end Decay;
  model FasterDecay "extends with a modifier"
    extends Decay(a = 3, x0 = 2);
  end FasterDecay;
  model Top
    Middle m(k = 7, b(c = 11));
    FasterDecay f;
    Decay g(a = m.b.c/10);
    output Real pc = m.b.c;
    output Real pd = m.b.d;
    output Real pk = m.k;
  end Top;
end Modifiers;
