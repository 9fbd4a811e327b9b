within ArmTracking.Units;
type Resistance = Real(final quantity="Resistance", final unit="Ohm", displayUnit="Ohm") "Electrical resistance [Ohm]";
