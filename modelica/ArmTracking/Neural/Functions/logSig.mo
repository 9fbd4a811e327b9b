within ArmTracking.Neural.Functions;
function logSig "Log-sigmoid activation 1/(1 + exp(-n)) (figure 4.3-e); applied elementwise to arrays"
  input Real n "Net input";
  output Real a "Activation in (0, 1)";
algorithm
  a := 1/(1 + exp(-n));
end logSig;
