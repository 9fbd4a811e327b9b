within ArmTracking.Units;
type Voltage = Real(unit="V") "Electrical voltage [V]";
