within ArmTracking.Functions;
function smoothSign "tanh(x), written with exp so that it never overflows (smooth replacement of sign(x))"
  input Real x "Argument";
  output Real y "tanh(x) in (-1, 1)";
protected
  Real ex "exp(-2|x|) in (0, 1]";
algorithm
  ex := exp(-2*abs(x));
  y := sign(x)*(1 - ex)/(1 + ex);
end smoothSign;
