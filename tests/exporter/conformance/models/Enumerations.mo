package Enumerations "Conformance models for section 4.9.5 (enumeration types)"
  type Size = enumeration(
      small "1st",
      medium "2nd",
      large "3rd",
      xlarge "4th") "T-shirt sizes";

  model Literals "literals, Integer(), relations, min and max of the type"
    parameter Size p = Size.large "a parameter of the enumeration type";
    Size s "small before t = 0.5, xlarge after";
    Integer k = Integer(s) "ordinal of s";
    Integer kp = Integer(p) "ordinal of p";
    Boolean bigger = s > Size.medium "s after medium in the order of the literals";
    Integer first = Integer(min(Size)) "ordinal of the first literal";
    Integer last = Integer(max(Size)) "ordinal of the last literal";
  equation
    s = if time < 0.5 then Size.small else Size.xlarge;
    annotation(experiment(StopTime = 1));
  end Literals;

  model Dimension "the type as an array dimension and as a for-range"
    Real x[Size] "one element per literal";
    Real y = x[Size.large] "an element chosen by a literal";
    Real total = sum(x[e] for e in Size) "a reduction over the type";
  equation
    for e in Size loop
      x[e] = Integer(e)*time;
    end for;
    annotation(experiment(StopTime = 1));
  end Dimension;

  model Fallback "without start, an enumeration variable starts at its min (4.9.5.1)"
    discrete Size s "assigned at t = 0.5";
    discrete Size t(start = Size.medium) "assigned at t = 0.5";
  equation
    when time > 0.5 then
      s = Size.large;
      t = pre(s);
    end when;
    annotation(experiment(StopTime = 1));
  end Fallback;

  model ToString "String() of an enumeration value compared with a text (4.9.5.2)"
    Size s = if time < 0.5 then Size.small else Size.large "changes at t = 0.5";
    Boolean isLarge = String(s) == "large" "true after t = 0.5";
    Boolean constant_ok = String(Size.medium) == "medium" "known when exported";
    annotation(experiment(StopTime = 1));
  end ToString;

  // ----------------------------------------------------------- to be rejected
  model IntegerFromLiteral "an enumeration value is not an Integer"
    Integer i = Size.small;
  end IntegerFromLiteral;

  model OtherEnumeration "two enumeration types are not compatible"
    type Color = enumeration(red, green);
    Size s = Color.red;
  end OtherEnumeration;

  model LiteralOutsideItsType "a literal is only found inside its type"
    Size s = small;
  end LiteralOutsideItsType;

  model Arithmetic "no arithmetic on enumeration values"
    Integer i = Size.small + 1;
  end Arithmetic;

  model IntegerSubscript "a dimension declared by Size is indexed by values of Size"
    Real x[Size] = {1, 2, 3, 4};
    Real y = x[2];
  end IntegerSubscript;
end Enumerations;
