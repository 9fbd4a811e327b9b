package Record
  record Point
    Real x;
    Real y;
  end Point;
  model UsesRecord
    Point p;
  equation
    p.x = time;
    p.y = 2*time;
  end UsesRecord;
end Record;
