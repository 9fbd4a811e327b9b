package DisplayUnits "quantity and displayUnit of Real variables in modelDescription.xml"
  type Angle = Real(final quantity="Angle", final unit="rad", displayUnit="deg");
  type AngularVelocity = Real(final quantity="AngularVelocity", final unit="rad/s",
    displayUnit="rpm");
  type Length = Real(final quantity="Length", final unit="m", displayUnit="mm");
  type Time = Real(final quantity="Time", final unit="s", displayUnit="ms");
  type Power = Real(final quantity="Power", final unit="W", displayUnit="kW");
  type Temperature = Real(final quantity="ThermodynamicTemperature", final unit="K",
    displayUnit="degC");
  model Spin "a wheel turning at w with a few display units"
    parameter AngularVelocity w = 10 "speed";
    parameter Length r = 0.25 "radius";
    parameter Time T = 0.5 "time constant";
    parameter Power P = 1500 "power";
    parameter Temperature theta = 300 "temperature";
    parameter Real g(unit="m/s2", displayUnit="furlong/fortnight2") = 9.81 "no known conversion";
    parameter Real h(unit="m/s2", displayUnit="furlong/fortnight2") = 1.62 "same unit again";
    Angle phi(start = 0, fixed = true) "angle";
    Length s "arc length";
    output Real y(quantity="Length", unit="m") "output with a quantity, no displayUnit";
  equation
    der(phi) = w;
    s = r * phi;
    y = s;
  end Spin;
end DisplayUnits;
