package Redeclarations "Chapter 7.3: replaceable elements, redeclarations, constraining types"

  model Base "The constraining interface: v = x*time"
    parameter Real x "slope";
    Real v;
  equation
    v = x*time;
  end Base;

  model Wider "A subtype of Base with one more parameter: w = y*time"
    parameter Real x = 3.5 "slope of v";
    parameter Real y = 0 "slope of w";
    Real v;
    Real w;
  equation
    v = x*time;
    w = y*time;
  end Wider;

  model Holder "A replaceable component; its modifier is also its constraining type's"
    replaceable Base a(x = 1);
  end Holder;

  model Merged "extends Holder(redeclare Wider a(y = 2)) is Wider a(x = 1, y = 2) (7.3.2)"
    extends Holder(redeclare Wider a(y = 2));
  end Merged;

  model Constrained "constrainedby: its modifiers apply to the declaration and later"
    replaceable Wider b(y = 1) constrainedby Base(x = 5);
  end Constrained;

  model ConstrainedRedeclared "b(y = 1) is not inherited, the constrainedby x = 5 is"
    extends Constrained(redeclare Wider b(y = 4));
  end ConstrainedRedeclared;

  model ElementRedeclare "redeclare as an element of a class that inherits the element"
    extends Holder;
    redeclare Wider a(y = 6);
  end ElementRedeclare;

  model PrefixesKept "the redeclaration keeps parameter and the dimensions (7.3)"
    model Inner
      replaceable parameter Real p[2] = {1, 2};
      Real q = p[1] + p[2];
    end Inner;
    Inner i(redeclare Real p = {3, 4});
  end PrefixesKept;

  model Scale "y = k*time"
    parameter Real k = 1 "slope";
    Real y = k*time;
  end Scale;

  model Offset "y = k*time + c"
    parameter Real k = 1 "slope";
    parameter Real c = 0 "offset";
    Real y = k*time + c;
  end Offset;

  model Circuit "a replaceable class: its modifier k = 100 is the constraining type's"
    replaceable model Part = Scale(k = 100);
    Part p;
  end Circuit;

  model Circuit2 "Part = Offset(c = 3) keeps k = 100 (the 7.3.2 resistor example)"
    extends Circuit(redeclare replaceable model Part = Offset(c = 3));
  end Circuit2;

  model Circuit3 "Part = Scale(k = 7): the c = 3 of Circuit2 is not inherited"
    extends Circuit2(redeclare replaceable model Part = Scale(k = 7));
  end Circuit3;

  model ClassExtends "redeclare model extends: adds z = 2*y to the inherited Part"
    extends Circuit;
    redeclare model extends Part
      Real z = 2*y;
    end Part;
  end ClassExtends;

  model NotReplaceable "only replaceable elements can get another type (7.3.4)"
    model Inner
      Base a(x = 1);
    end Inner;
    Inner i(redeclare Wider a); // not replaceable
  end NotReplaceable;

  model FinalElement "a final element cannot be redeclared (7.3.4)"
    model Inner
      final replaceable Base a(x = 1);
    end Inner;
    Inner i(redeclare Wider a); // final element
  end FinalElement;

  model ConstantElement "a constant cannot be redeclared (7.3.4)"
    model Inner
      replaceable constant Real c = 1;
    end Inner;
    Inner i(redeclare constant Real c = 2); // constant element
  end ConstantElement;

  model NotSubtype "the new type must be a subtype of the constraining type (7.3.2)"
    model Other
      parameter Real z = 1;
    end Other;
    Holder h(redeclare Other a); // lacks x and v
  end NotSubtype;

  model WrongDims "the types of a declaration and its constraining type: same dimensions"
    type Real3 = Real[3];
    type Real23 = Real[2, 3];
    replaceable Real3 x[2] = {{1, 2, 3}, {4, 5, 6}} constrainedby Real23; // dimensions
  end WrongDims;

  model Twice "a redeclaration without replaceable cannot be redeclared again (7.3.4)"
    model Once
      extends Holder(redeclare Base a(x = 2));
    end Once;
    Once o(redeclare Wider a); // redeclared twice
  end Twice;

  model ExtendsFixed "class extends needs a replaceable inherited class (7.3.1)"
    model Fixed
      model Part = Scale;
      Part p;
    end Fixed;
    extends Fixed;
    redeclare model extends Part // Part is not replaceable
      Real z = 1;
    end Part;
  end ExtendsFixed;
end Redeclarations;
