package RejectedClasses
  "Declarations and specialized classes (MLS chapter 4, 13.1): each invalid model beside a
   valid neighbour"

  model Hidden
  protected
    Real x = 23.0;
  end Hidden;

  model Shown
    Real x = 23.0;
  end Shown;

  model ProtectedComponentAccess
    Hidden a;
    Real y = a.x * time; //! ProtectedComponentAccess
  end ProtectedComponentAccess;

  model PublicComponentAccess
    Shown a;
    Real y = a.x * time;
  end PublicComponentAccess;

  model Outer
  protected
    Shown b;
  end Outer;

  model OuterPublic
    Shown b;
  end OuterPublic;

  model ProtectedNestedAccess
    Outer a;
    Real y = a.b.x * time; //! ProtectedNestedAccess
  end ProtectedNestedAccess;

  model PublicNestedAccess
    OuterPublic a;
    Real y = a.b.x * time;
  end PublicNestedAccess;

  package Lib
    model Open
      Real z = time;
    end Open;
  protected
    model Closed
      Real z = time;
    end Closed;
  end Lib;

  model ProtectedClassAccess
    Lib.Closed c; //! ProtectedClassAccess
  end ProtectedClassAccess;

  model PublicClassAccess
    Lib.Open c;
  end PublicClassAccess;

  model HiddenBase
  protected
    extends Shown;
  end HiddenBase;

  model ShownBase
    extends Shown;
  end ShownBase;

  model ProtectedExtendsAccess
    HiddenBase b;
    Real y = b.x * time; //! ProtectedExtendsAccess
  end ProtectedExtendsAccess;

  model PublicExtendsAccess
    ShownBase b;
    Real y = b.x * time;
  end PublicExtendsAccess;

  model ProtectedModified
    Hidden a(x = 4.0); //! ProtectedModified
  end ProtectedModified;

  model ProtectedModifiedInExtends "a base class modification may modify it (4.1)"
    extends Hidden(x = 4.0);
    Real y = x * time;
  end ProtectedModifiedInExtends;

  model ComponentAndClassSameName
    Real x = time; //! ComponentAndClassSameName
    model x
    end x;
  end ComponentAndClassSameName;

  model ComponentAndClassDifferentNames
    Real x = time;
    model X
    end X;
  end ComponentAndClassDifferentNames;

  model ReservedName
    Real Integer = time; //! ReservedName
  end ReservedName;

  model UnreservedName
    Real integer_ = time;
  end UnreservedName;

  model ParameterModelComponent
    parameter Shown m; //! ParameterModelComponent
  end ParameterModelComponent;

  model ModelComponent
    Shown m;
  end ModelComponent;

  connector OutPin
    Real e;
    output Real x;
  end OutPin;

  connector PlainPin
    Real e;
    flow Real f;
    Real x;
  end PlainPin;

  model InputOnOutputConflict
    input OutPin c(e = 1.0, x = 2.0); //! InputOnOutputConflict
  end InputOnOutputConflict;

  connector Signals
    Real e;
    Real x;
  end Signals;

  model InputOnPlainConnector
    input Signals c(e = 1.0, x = 2.0);
  end InputOnPlainConnector;

  model InputOnConnectorWithFlow
    input PlainPin c(e = 1.0, x = 2.0); //! InputOnConnectorWithFlow
  end InputOnConnectorWithFlow;

  connector SwitchPin
    Real e;
    flow Boolean f; //! FlowBoolean
  end SwitchPin;

  model FlowBoolean
    SwitchPin c;
  equation
    c.e = time;
  end FlowBoolean;

  model FlowReal
    PlainPin c;
  equation
    c.e = time;
    c.x = 1;
  end FlowReal;

  model ConstantWithoutValue
    constant Real c; //! ConstantWithoutValue
    Real x = c * time;
  end ConstantWithoutValue;

  model ConstantWithValue
    constant Real c = 1;
    Real x = c * time;
  end ConstantWithValue;

  model Counter
    discrete Real x(start = 0, fixed = true);
  end Counter;

  model CountsInside
    discrete Real x(start = 0, fixed = true);
  equation
    when sample(0, 0.1) then
      x = pre(x) + 1;
    end when;
  end CountsInside;

  model WhenAssignsSubModelVariable
    Counter m;
  equation
    when sample(0, 0.1) then
      m.x = pre(m.x) + 1; //! WhenAssignsSubModelVariable
    end when;
  end WhenAssignsSubModelVariable;

  model WhenAssignsOwnVariable
    CountsInside m;
  end WhenAssignsOwnVariable;

  partial model PartialSource
    Real y;
  end PartialSource;

  model CompleteSource
    extends PartialSource;
  equation
    y = time;
  end CompleteSource;

  model PartialComponent
    PartialSource s; //! PartialComponent
  end PartialComponent;

  model CompleteComponent
    CompleteSource s;
  end CompleteComponent;

  model Single
    Real x = time;
  end Single;

  model Prefixed = input Single;

  model PrefixedBaseWithComponent
    extends Prefixed; //! PrefixedBaseWithComponent
    Real y = 2.0;
  end PrefixedBaseWithComponent;

  model PlainBaseWithComponent
    extends Single;
    Real y = 2.0;
  end PlainBaseWithComponent;

  connector EquationPin
    Real e;
    flow Real f;
  equation
    e = 1.0; //! ConnectorWithEquation
  end EquationPin;

  model ConnectorWithEquation
    EquationPin p;
  end ConnectorWithEquation;

  model ConnectorEquationOutside
    PlainPin p;
  equation
    p.e = 1.0;
    p.x = time;
  end ConnectorEquationOutside;

  connector SecretPin
    Real e;
    flow Real f;
  protected
    Real s = 1; //! ConnectorWithProtected
  end SecretPin;

  model ConnectorWithProtected
    SecretPin p(e = time);
  end ConnectorWithProtected;

  model ConnectorAllPublic
    PlainPin p(e = time, x = 1);
  end ConnectorAllPublic;

  connector ModelPin
    Real e;
    Single m; //! ConnectorContainsModel
  end ModelPin;

  model ConnectorContainsModel
    ModelPin p(e = time);
  end ConnectorContainsModel;

  connector RealOut = output Real;
  connector RealIn = input Real;

  block Gain
    PlainPin c; //! BlockConnectorWithoutDirection
  equation
    c.x = 2 * c.e;
  end Gain;

  model BlockConnectorWithoutDirection
    Gain g(c(e = time));
  end BlockConnectorWithoutDirection;

  block GainIO
    RealIn u;
    RealOut y = 2 * u;
  end GainIO;

  model BlockConnectorsWithDirection
    GainIO g(u = time);
  end BlockConnectorsWithDirection;

  package Settings
    parameter Real p = 1; //! PackageWithParameter
  end Settings;

  package Constants
    constant Real p = 1;
  end Constants;

  model PackageWithParameter
    Real x = Settings.p * time;
  end PackageWithParameter;

  model PackageWithConstant
    Real x = Constants.p * time;
  end PackageWithConstant;
end RejectedClasses;
