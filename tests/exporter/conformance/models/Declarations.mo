package Declarations "Conformance models for chapter 4 (classes, short classes, declarations)"

  // ------------------------------------------------- 4.5.1: short class definitions
  model Tank
    parameter Real area = 1;
    Real level(start = 2, fixed = true);
  equation
    der(level) = -area*time;
  end Tank;

  model WideTank = Tank(area = 3) "a short class with a modifier";
  model WiderTank = WideTank(level(start = 5)) "a short class of a short class";

  model ShortClassComponents
    WideTank a "area = 3 from the short class";
    WiderTank b "area = 3, level.start = 5";
    WideTank c(area = 4) "the component's modifier wins over the short class's";
  end ShortClassComponents;

  model ShortClassTop = Tank(area = 2) "the exported class itself is a short class";

  type Length = Real(unit = "m", start = 2);
  type ShortLength = Length(start = 0.5) "a type of a type: the outer start wins";

  model ShortTypes
    Length x(fixed = true);
    ShortLength y(fixed = true);
    ShortLength z(start = 7, fixed = true) "the declaration's start wins";
  equation
    der(x) = 1;
    der(y) = 1;
    der(z) = 1;
  end ShortTypes;

  connector RealIn = input Real(start = 4) "a connector short class with a modifier";

  model InputConnector
    RealIn u;
    Real y = 2*u;
  end InputConnector;

  connector Pin
    Real v;
    flow Real i;
  end Pin;

  connector HighPin = Pin(v(start = 9, fixed = true));

  model PinSource "a short connector class carries its modifier into the component"
    HighPin p;
  equation
    der(p.v) = 1;
  end PinSource;

  model SourceUse
    PinSource s;
  end SourceUse;

  model ScopeDefault
    parameter Real k = 1;
    Real y = 2;
  end ScopeDefault;

  model ShortClassScope "4.5.1: the modifier of a short class is looked up where it is written"
    parameter Real k = 6;
    model Scaled = ScopeDefault(y = k);
    Scaled s;
  end ShortClassScope;

  // ------------------------------------------- 10.1: array declarations, both forms
  type Vec3 = Real[3];
  type Mat23 = Vec3[2] "Real[2, 3]";

  model TypePrefixArrays
    Real[2] a = {4, 5}*time;
    parameter Real[2, 3] m = {{1, 2, 3}, {4, 5, 6}};
    Real[2] b[3] = {{1, 2}, {3, 4}, {5, 6}}*time "3x2: the component's dimensions first";
    Vec3 c[2] = {{1, 2, 3}, {4, 5, 6}}*time "2x3";
    Mat23 d = {{1, 2, 3}, {4, 5, 6}}*time "2x3";
    Real e = m[2, 3]*time;
  end TypePrefixArrays;

  model TypePrefixWrongShape "Real[2] a[3] is 3x2: a 2x3 binding does not fit"
    Real[2] a[3] = {{1, 2, 3}, {4, 5, 6}}; // wrong shape
  end TypePrefixWrongShape;

  // ----------------------------------------- 10.1 / 3.8.4: Integer and Boolean arrays
  model IntegerArrays
    Integer x[3, 2] = {{1, 2}, {3, 4}, {5, 6}};
    parameter Integer p[3, 2] = {{1, 2}, {3, 4}, {5, 6}};
    discrete Integer d[2] = {7, 8};
    Integer[2] q = {9, 10};
    Boolean b[2] = {true, false};
    parameter Boolean pb[2] = {false, true};
    Real r = p[3, 2]*time;
  end IntegerArrays;

  model IntegerArrayUse "an Integer variable computed from an element of an Integer array"
    Integer x[3, 2] = {{1, 2}, {3, 4}, {5, 6}};
    Integer y;
  equation
    y = x[3, 2];
  end IntegerArrayUse;

  // ---------------------------------------------- a model without variables
  model OnlyAsserts "no variables: its FMU declares the independent variable time"
  equation
    assert(1 < 2, "one is less than two");
  end OnlyAsserts;

  model Empty
  end Empty;

  model EmptyArrays "arrays of size zero have no scalar variables (10.1)"
    Real x[0];
    Real[0] y;
  end EmptyArrays;
end Declarations;
