package ImplicitRanges "Conformance models for sections 8.3.2.2, 11.2.2.1 and 11.2.2.2 (ranges)"
  type Axis = enumeration(x, y, z) "an enumeration to index by";

  model Equations "for i loop: the range 1:size(x, 1) (8.3.2.2)"
    Real x[4];
    Real y[4];
  equation
    for i loop
      x[i] = i*time;
    end for;
    for i loop
      y[i] = 2*x[i];
    end for;
    annotation(experiment(StopTime = 1));
  end Equations;

  model Statements "for i loop and for i, j loop in an algorithm (11.2.2.2)"
    Real x[3];
    Integer m[2, 3];
  algorithm
    for i loop
      x[i] := i + time;
    end for;
    for i, j loop
      m[i, j] := 10*i + j;
    end for;
    annotation(experiment(StopTime = 1));
  end Statements;

  model Reduction "a reduction and an array constructor without range"
    Real x[3] = {1, 2, 3}*time;
    Real s = sum(x[i]^2 for i);
    Real v[3] = {x[i]*i for i};
    annotation(experiment(StopTime = 1));
  end Reduction;

  model TypeRanges "the range of an enumeration or Boolean dimension (11.2.2.1)"
    Real a[Axis];
    Real b[Boolean];
    Real c[Boolean];
    Real d[Axis];
  equation
    for e loop
      a[e] = Integer(e)*time;
    end for;
    for v loop
      b[v] = if v then time else -time;
    end for;
    for v in false:true loop
      c[v] = if v then 2*time else 3*time;
    end for;
    for e in Axis.y:Axis.z loop
      d[e] = Integer(e);
    end for;
    d[Axis.x] = -1;
    annotation(experiment(StopTime = 1));
  end TypeRanges;

  model BooleanStatements "a for-statement over Boolean"
    Real b[Boolean];
  algorithm
    for v in Boolean loop
      b[v] := if v then 5*time else 7*time;
    end for;
    annotation(experiment(StopTime = 1));
  end BooleanStatements;

  // ----------------------------------------------------------- to be rejected
  model Ambiguous "the subscripted arrays give different ranges"
    Real x[3];
    Real y[2] = {1, 2};
  equation
    for i loop
      x[i] = y[i];
    end for;
  end Ambiguous;

  model NoSubscript "the iterator subscripts nothing"
    Real x[2];
  equation
    for i loop
      x = {i, i};
    end for;
  end NoSubscript;
end ImplicitRanges;
