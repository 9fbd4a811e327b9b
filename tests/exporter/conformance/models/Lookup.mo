package Lookup "Conformance models for chapter 5 (scoping and name lookup) and 7.1"
  extends Icons.TestPackage; // a package extending a class declared inside it

  package Icons
    package TestPackage
    end TestPackage;
  end Icons;

  constant Real g = 9.5;

  // ---------------------------------------- 7.1: base classes looked up in the class
  model Gain
    Real k = 3;
  end Gain;

  model LocalBase "extends a class declared in the extending class itself"
    model Own
      Real x = 2*time;
    end Own;
    extends Own;
    Real y = x + 1;
    Gain gn "Gain is looked up through LocalBase, whose base class is its own Own";
  end LocalBase;

  // ------------------------------------------- 5.3: constants of enclosing classes
  package Base
    constant Real c = 2;
  end Base;

  package Derived
    extends Base;
  end Derived;

  model Constants
    Real a = Derived.c*time "5.3.2: c inherited by the package Derived";
    Real b = g*time "5.3.1: a constant of an enclosing package";
    Real c = .Lookup.Derived.c*time "5.3.3: global lookup";
  end Constants;

  model EnclosingVariable
    parameter Real p = 1;
    model Inner
      Real y = p; // not a constant
    end Inner;
    Inner i;
  end EnclosingVariable;

  // ----------------------------------------------------- errors name what is missing
  model MissingClass
    Missing m; // missing class
  end MissingClass;

  model MissingMember
    Lookup.Derived.Nope n; // missing member
  end MissingMember;

  model ClassAsValue
    Real x = Base; // a package as a value
  end ClassAsValue;

  // ------------------------------------- valid Modelica the exporter does not translate
  model BuiltinNotTranslated
    Boolean t = terminal(); // built-in
  end BuiltinNotTranslated;

  model FunctionThroughComponent
    model A
      function f
        input Real u;
        output Real y;
      algorithm
        y := 2*u;
      end f;
    end A;
    A a;
    Real x = a.f(time); // through a component
  end FunctionThroughComponent;

  model TypeAsRange
    Real x;
  algorithm
    x := 0;
    for b in Boolean loop // a type as range
      x := x + 1;
    end for;
  end TypeAsRange;
end Lookup;
