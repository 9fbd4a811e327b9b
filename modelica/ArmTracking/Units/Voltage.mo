within ArmTracking.Units;
type Voltage = Real(final quantity="ElectricPotential", final unit="V", displayUnit="V") "Electrical voltage [V]";
