within ArmTracking.Interfaces;
connector RealInput = input Real "Connector with one input signal of type Real";
