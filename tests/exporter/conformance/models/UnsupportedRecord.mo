package UnsupportedRecord "A valid record: translated when a model uses it, not exported itself"

  record Point
    Real a;
    Real b = 2;
  end Point;

  model UsesPoint "A record component with a modifier"
    Point p(a = 1);
  end UsesPoint;
end UnsupportedRecord;
