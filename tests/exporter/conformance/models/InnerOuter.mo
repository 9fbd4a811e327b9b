package InnerOuter "Chapter 5.4: outer elements reference the nearest enclosing inner one"

  model Probe "reads the field g of its enclosing instances"
    outer parameter Real g "the nearest inner g";
    Real y = g*time;
  end Probe;

  model Room "a nearer inner g shadows the one above"
    inner parameter Real g = 3 "the room's field";
    Probe p;
  end Room;

  model World "inner g at the top: p.g is g; the room's probe sees the room's g"
    inner parameter Real g = 9.81 "the world's field";
    Probe p;
    Room room;
  end World;

  model Enable "inner outer: local references are the outer one (5.5)"
    outer Boolean on;
    Real x = if on then time else -time;
  end Enable;

  model Sub "passes on 'on and mine' to the elements below it"
    parameter Boolean mine = false;
    inner outer Boolean on = on and mine;
    Enable e;
    Real seen = if on then 1 else 0 "the outer on";
  end Sub;

  model Top
    inner Boolean on = true;
    Sub s;
  end Top;

  model NoInner "no inner g: one is added at the top of the model (5.4)"
    Probe p;
  end NoInner;

  model Modified "an outer declaration has no modification (5.4)"
    model M
      outer Real g = 2; // modified outer
    end M;
    inner Real g = 1;
    M m;
  end Modified;

  model NotSubtype "the inner must be a subtype of the outer (5.4)"
    model M
      outer Integer n; // Integer outer
    end M;
    inner Real n = 1;
    M m;
  end NotSubtype;

  model OtherSize "the dimensions of outer and inner agree"
    model M
      outer Real v[3]; // three elements
    end M;
    inner Real v[2] = {1, 2};
    M m;
  end OtherSize;

  model Mismatch "two outers without inner of different classes (5.4)"
    model A
      outer Real q;
    end A;
    model B
      outer Integer q; // another class
    end B;
    A a;
    B b;
  end Mismatch;
end InnerOuter;
