package Record
  operator record Point
    Real x;
    Real y;
    encapsulated operator function '+'
      input Point a;
      input Point b;
      output Point c;
    algorithm
      c := Point(a.x + b.x, a.y + b.y);
    end '+';
  end Point;
  model UsesRecord
    Point p;
  equation
    p.x = time;
    p.y = 2*time;
  end UsesRecord;
end Record;
