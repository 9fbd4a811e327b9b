package Stream
  connector FluidPort
    Real p;
    flow Real m_flow;
    stream Real h_outflow;
  end FluidPort;
  model UsesStream
    FluidPort port;
  equation
    port.p = 1;
    port.h_outflow = 2;
  end UsesStream;
end Stream;
