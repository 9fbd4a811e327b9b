package Records "Records (4.7, 12.6): components, bindings, constructors, equations"

  record Point "Two coordinates"
    Real x "abscissa";
    Real y = 0 "ordinate";
  end Point;

  record Gains "Parameters in a record"
    parameter Real k = 2 "gain";
    parameter Real d = 0.5 "damping";
    constant Real c = 10 "not an input of the constructor (12.6)";
  end Gains;

  record Pair "Two values without defaults (for record equations)"
    Real u;
    Real v;
  end Pair;

  record Segment "A record of records"
    Pair a;
    Pair b;
  end Segment;

  model Fields "record components, modifiers and field access"
    Point p(x = 2*time) "y keeps its default 0";
    Point q(x = time, y = 3);
    Real s = p.x + q.y;
  end Fields;

  model Constructor "the implicit constructor: positional, named and default arguments"
    Point p = Point(time, 4);
    Point q = Point(y = 5, x = 2*time);
    Point r = Point(3*time) "y from the record's default 0";
    parameter Gains g = Gains(3) "d = 0.5 from the default, c is a constant";
    Real u = g.k*time + g.d + g.c;
  end Constructor;

  model Equations "r1 = r2 is one equation per field; a record bound to another"
    Pair p;
    Pair q;
    Segment s(a = Pair(time, 1));
    Pair m = s.a;
  equation
    p = Pair(time, 2*time);
    q = p;
    s.b = q;
  end Equations;

  model ParameterRecord "the prefix parameter of a record component applies to its fields"
    parameter Point p(x = 1.5, y = 2.5);
    Real z = (p.x + p.y)*time;
  end ParameterRecord;

  connector Port "a connector with a record element (9.3.1: 2 potentials, 2 flows)"
    Pair e;
    flow Pair f;
  end Port;

  model Source "drives the potentials of its port"
    Port port;
  equation
    port.e = Pair(time, 2*time);
  end Source;

  model Sink "draws f = (2 u, 3 v) on its port"
    Port port;
  equation
    port.f.u = 2*port.e.u;
    port.f.v = 3*port.e.v;
  end Sink;

  model Connected "connect() through record elements: potentials equal, flows sum to 0"
    Source s;
    Sink k;
  equation
    connect(s.port, k.port);
  end Connected;

  model TooManyArguments
    Point p = Point(1, 2, 3); // three arguments
  end TooManyArguments;

  model UnknownNamedArgument
    Point p = Point(x = 1, z = 2); // no element z
  end UnknownNamedArgument;

  model UnbalancedConnector "a record connector with 2 potentials and 1 flow (9.3.1)"
    connector Bad
      Point e;
      flow Real f;
    end Bad; // unbalanced
    Bad b;
  equation
    b.e = Point(1, 2);
  end UnbalancedConnector;

  model FinalField "a final record element cannot be modified (7.2.6)"
    record R
      final parameter Real a = 1;
    end R;
    R r(a = 2); // modifies a final element
  end FinalField;

  model RecordInput "records as function inputs or outputs are not translated"
    function norm
      input Point p;
      output Real n;
    algorithm
      n := sqrt(p.x^2 + p.y^2);
    end norm;
    Point p(x = time, y = 1);
    Real n = norm(p); // record argument
  end RecordInput;
end Records;
