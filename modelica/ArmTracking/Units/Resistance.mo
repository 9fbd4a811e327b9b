within ArmTracking.Units;
type Resistance = Real(unit="Ohm") "Electrical resistance [Ohm]";
