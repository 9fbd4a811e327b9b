package Modifiers "Conformance models for chapter 7 (modifications through short classes and extends)"

  model A
    parameter Real x = 1;
    Real y = x*time;
  end A;

  model B = A(x = 3);
  model C = B(x = 5) "a short class of a short class";

  model D
    extends B; // extends a short class: its modifier applies
  end D;

  model E
    extends B(x = 4); // the modifier of the extends-clause is outer to the short class
  end E;

  model Holder
    A a;
  end Holder;

  model H = Holder(a(x = 2)) "a nested modification in a short class";

  model Priority "7.2.4: outer modifications override inner ones"
    B b1 "3, from B";
    C c1 "5, from C over B";
    B b2(x = 7) "7, the declaration over B";
    C c2(x = 9) "9, the declaration over C over B";
    D d "3";
    E e "4";
    H h1 "2";
    H h2(a(x = 8)) "8";
  end Priority;

  model FinalShort = A(final x = 2);

  model FinalOverridden "7.2.6: a final modification cannot be modified again"
    FinalShort f(x = 3); // overrides final
  end FinalOverridden;

  model UnknownInExtends
    extends A(z = 1); // no element z
  end UnknownInExtends;

  model UnknownInShort = A(w = 2); // no element w

  model ClassModification "a modification of a local class of the base class"
    model K
      model Inner
        Real v = 1;
      end Inner;
      Inner part;
    end K;
    extends K(Inner(v = 4)); // modifies the class Inner
  end ClassModification;

  // 7.1: an element inherited and declared again
  model Twice
    Real x = 2*time;
  end Twice;

  model IdenticalDuplicate "identical declarations: one x"
    Real x = 2*time;
    extends Twice;
  end IdenticalDuplicate;

  model DifferentDuplicate
    Real x = 3*time; // differs from Twice.x
    extends Twice;
  end DifferentDuplicate;

  // 7.1.3: a connector may extend a type
  type OutputReal = output Real(unit = "V");

  connector Signal
    extends OutputReal;
  end Signal;

  model ConnectorOfType
    Signal s = 4*time;
  end ConnectorOfType;

  // 7.2.4, the example of the specification: classes inherited from base classes
  class C1
    class C11
      parameter Real x;
    end C11;
  end C1;

  class C2
    class C21
      Real z = 2*time;
    end C21;
  end C2;

  model C3
    extends C1;
    C11 t(x = 3) "ok, C11 has been inherited from C1";
    C21 u "ok, even though C21 is inherited below";
    extends C2;
  end C3;
end Modifiers;
