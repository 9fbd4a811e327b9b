package RejectedInheritance
  "Inheritance and modification (MLS chapter 7): each invalid model beside a valid
   neighbour"

  model Source
    output Real y = time;
  end Source;

  block SourceBlock
    output Real y = time;
  end SourceBlock;

  block FromModel
    extends Source; //! BlockExtendsModel
  end FromModel;

  block FromBlock
    extends SourceBlock;
  end FromBlock;

  model BlockExtendsModel
    FromModel b;
  end BlockExtendsModel;

  model BlockExtendsBlock
    FromBlock b;
  end BlockExtendsBlock;

  connector Pin
    Real v;
    flow Real i;
  end Pin;

  model PinModel
    Real v;
    flow Real i;
  end PinModel;

  connector ModelPin
    extends PinModel; //! ConnectorExtendsModel
  end ModelPin;

  connector PinPin
    extends Pin;
  end PinPin;

  model ConnectorExtendsModel
    ModelPin p(v = time);
  end ConnectorExtendsModel;

  model ConnectorExtendsConnector
    PinPin p(v = time);
  end ConnectorExtendsConnector;

  model Doubler
    input Real u = 0;
    output Real y = 2 * u;
  end Doubler;

  function double
    extends Doubler; //! FunctionExtendsModel
  end double;

  function plainDouble
    input Real u;
    output Real y = 2 * u;
  algorithm
  end plainDouble;

  model FunctionExtendsModel
    Real x = double(time);
  end FunctionExtendsModel;

  model FunctionWithoutExtends
    Real x = plainDouble(time);
  end FunctionWithoutExtends;

  package Parts
    constant Real c = 2;
  end Parts;

  model ModelExtendsPackage
    extends Parts; //! ModelExtendsPackage
    Real x = time;
  end ModelExtendsPackage;

  model ModelExtendsModel
    extends Source;
    Real x = time;
  end ModelExtendsModel;

  model A
    parameter Real x = 0;
    Real z = x * time;
  end A;

  model DuplicateModification
    A a(x = 1, x = 2); //! DuplicateModification
  end DuplicateModification;

  model SingleModification
    A a(x = 1);
  end SingleModification;

  model DuplicateAttribute
    Real y(start = 1, start = 2, fixed = true); //! DuplicateAttribute
  equation
    der(y) = -y;
  end DuplicateAttribute;

  model DifferentAttributes
    Real y(start = 1, fixed = true);
  equation
    der(y) = -y;
  end DifferentAttributes;

  model B
    parameter Real c = 0;
    parameter Real d = 0;
    Real z = (c + d) * time;
  end B;

  model AB
    B b;
  end AB;

  model DuplicateNested
    AB a(b.c = 1, b(c = 2)); //! DuplicateNested
  end DuplicateNested;

  model NestedDifferentElements
    AB a(b.c = 1, b(d = 2));
  end NestedDifferentElements;

  model C1
    parameter Real x[3] = zeros(3);
    Real s = sum(x) * time;
  end C1;

  model C2 = C1(x = ones(3), x = {1, 2, 3}); //! DuplicateInShortClass

  model C3 = C1(x = {1, 2, 3});

  model DuplicateInShortClass
    C2 c;
  end DuplicateInShortClass;

  model SingleInShortClass
    C3 c;
  end SingleInShortClass;

  model Fixed
    A a(final x = 1);
  end Fixed;

  model FinalModified
    Fixed f(a(x = 2)); //! FinalModified
  end FinalModified;

  model FinalKept
    Fixed f;
  end FinalKept;

  model WithInner
    model Part
      Real x = 2 * time;
    end Part;
  end WithInner;

  model InheritedClassDiffers
    extends WithInner; //! InheritedClassDiffers
    model Part
      Real x = 3 * time;
    end Part;
    Part p;
  end InheritedClassDiffers;

  model InheritedClassIdentical
    extends WithInner;
    model Part
      Real x = 2 * time;
    end Part;
    Part p;
  end InheritedClassIdentical;
end RejectedInheritance;
