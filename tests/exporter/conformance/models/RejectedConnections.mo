package RejectedConnections
  "Connections (MLS chapter 9): each invalid model beside a valid neighbour"
  connector RealIn = input Real;
  connector RealOut = output Real;

  connector Pin
    Real v;
    flow Real i;
  end Pin;

  block Src
    RealOut y = time;
  end Src;

  block Gain
    RealIn u;
    RealOut y = 2 * u;
  end Gain;

  model TwoInsideOutputs
    Src a, b;
  equation
    connect(a.y, b.y); //! TwoInsideOutputs
  end TwoInsideOutputs;

  model OutputToInput
    Src a;
    Gain b;
  equation
    connect(a.y, b.u);
  end OutputToInput;

  model Driven "its input ri, bound to 1, is a source inside Driven; so is s.y"
    RealIn ri = 1.0;
    Src s;
  equation
    connect(ri, s.y); //! OutsideInputAndInsideOutput
  end Driven;

  model OutsideInputAndInsideOutput
    Driven d;
  end OutsideInputAndInsideOutput;

  model Forwarding
    RealIn ri = 1.0;
    Gain g;
  equation
    connect(ri, g.u);
  end Forwarding;

  model OutsideInputToInsideInput
    Forwarding d;
  end OutsideInputToInsideInput;

  model Chain
    RealIn ri = 1.0;
    Gain g;
    Src s;
  equation
    connect(ri, g.u);
    connect(g.u, s.y); //! TwoSourcesIndirect
  end Chain;

  model TwoSourcesIndirect
    Chain c;
  end TwoSourcesIndirect;

  model Fanout
    RealIn ri = 1.0;
    Gain g1, g2;
  equation
    connect(ri, g1.u);
    connect(g1.u, g2.u);
  end Fanout;

  model OneSourceIndirect
    Fanout c;
  end OneSourceIndirect;

  model Twin
    RealIn u1 = 1.0;
    RealIn u2;
  equation
    connect(u1, u2); //! TwoOutsideInputs
  end Twin;

  model TwoOutsideInputs
    Twin t;
  end TwoOutsideInputs;

  model Single
    RealIn u1 = 1.0;
    Gain g;
  equation
    connect(u1, g.u);
  end Single;

  model OneOutsideInput
    Single t;
  end OneOutsideInput;

  model InputsWithoutSource
    Gain a, b;
  equation
    connect(a.u, b.u); //! InputsWithoutSource
  end InputsWithoutSource;

  model InputsWithSource
    Src s;
    Gain a, b;
  equation
    connect(a.u, b.u);
    connect(s.y, a.u);
  end InputsWithSource;

  model ConnectNonConnector
    Real x, y;
  equation
    x = time;
    connect(x, y); //! ConnectNonConnector
  end ConnectNonConnector;

  model ConnectConnectors
    Pin p1, p2;
  equation
    p1.v = time;
    p1.i = 1;
    connect(p1, p2);
  end ConnectConnectors;

  model PinPair
    Pin c1, c2;
  end PinPair;

  model Deep
    PinPair b;
  end Deep;

  model ConnectDeepReference
    Deep a;
  equation
    connect(a.b.c1, a.b.c2); //! ConnectDeepReference
    a.b.c1.v = time;
  end ConnectDeepReference;

  model ConnectComponentConnectors
    PinPair b1, b2;
  equation
    connect(b1.c1, b2.c1);
    b1.c1.v = time;
    b1.c1.i = 1;
    b1.c2.v = 1;
    b2.c2.v = 2;
  end ConnectComponentConnectors;

  model ParameterConnector
    parameter RealIn k = 2; //! ParameterConnector
    Real y = k * time;
  end ParameterConnector;

  model InputConnector
    RealIn k;
    Real y = k * time;
  end InputConnector;

  connector ParamPin
    parameter Real x = 1;
    Real e;
    flow Real f;
  end ParamPin;

  connector VarPin
    Real x;
    Real e;
    flow Real f;
  end VarPin;

  model ParameterToVariable
    ParamPin a;
    VarPin b;
  equation
    connect(a, b); //! ParameterToVariable
    a.e = time;
  end ParameterToVariable;

  connector CausalPin
    input Real x;
    Real e;
    flow Real f;
  end CausalPin;

  connector CausalPin2
    output Real x;
    Real e;
    flow Real f;
  end CausalPin2;

  model Holder1
    CausalPin p;
  end Holder1;

  model Holder2
    CausalPin2 p;
  equation
    p.x = time;
  end Holder2;

  model Holder3
    VarPin p;
  end Holder3;

  model VariableToVariable
    VarPin a;
    VarPin b;
  equation
    connect(a, b);
    a.e = time;
    a.x = 1;
    a.f = 1;
  end VariableToVariable;

  model CausalToNonCausal
    Holder1 a;
    Holder3 b;
  equation
    connect(a.p, b.p); //! CausalToNonCausal
    a.p.e = time;
  end CausalToNonCausal;

  model CausalToCausal
    Holder1 a;
    Holder2 b;
  equation
    connect(a.p, b.p);
    a.p.e = time;
    a.p.f = 1;
  end CausalToCausal;

  connector CountPin
    Integer e;
  end CountPin;

  connector LevelPin
    Real e;
  end LevelPin;

  model IntegerToReal
    CountPin a;
    LevelPin b;
  equation
    connect(a, b); //! IntegerToReal
    a.e = 1;
  end IntegerToReal;

  model RealToReal
    LevelPin a;
    LevelPin b;
  equation
    connect(a, b);
    a.e = time;
  end RealToReal;

  connector Vec2
    Real e[2];
  end Vec2;

  connector Vec3
    Real e[3];
  end Vec3;

  model DifferentSizes
    Vec2 a;
    Vec3 b;
  equation
    connect(a, b); //! DifferentSizes
    a.e = {time, 1};
  end DifferentSizes;

  model SameSizes
    Vec2 a;
    Vec2 b;
  equation
    connect(a, b);
    a.e = {time, 1};
  end SameSizes;

  model HiddenPin
    Pin pub;
  protected
    Pin priv;
  equation
    priv.v = time;
    pub.v = time;
  end HiddenPin;

  model ProtectedConnector
    HiddenPin h;
    Pin p;
  equation
    connect(h.priv, p); //! ProtectedConnector
  end ProtectedConnector;

  model PublicConnector
    HiddenPin h;
    Pin p;
  equation
    connect(h.pub, p);
    p.i = 1;
  end PublicConnector;

  expandable connector Bus
    Real x;
  end Bus;

  model ModifyExpandable
    Bus bus(x = 1.0); //! ModifyExpandable
  end ModifyExpandable;

  model ConnectExpandable
    Src s;
    Bus bus;
  equation
    connect(s.y, bus.x);
  end ConnectExpandable;
end RejectedConnections;
