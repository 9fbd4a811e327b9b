package ComponentArray
  model Decay
    Real x(start = 1, fixed = true);
  equation
    der(x) = -x;
  end Decay;
  model UsesComponentArray
    Decay d[2];
  end UsesComponentArray;
end ComponentArray;
