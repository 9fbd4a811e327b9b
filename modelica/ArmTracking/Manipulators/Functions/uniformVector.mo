within ArmTracking.Manipulators.Functions;
function uniformVector
  "Reproducible pseudo-random values uniform in [-scale, scale) from the Park-Miller minimal standard generator s := 16807 s mod (2^31 - 1) started at seed, a small seed gives a first value near -scale: take a large one (every product stays below 2^53: the sequence is exact in double precision)"
  input Integer n(min=1) "Number of values";
  input Integer seed(min=1) "Seed, 1 <= seed < 2^31 - 1";
  input Real scale "Half-width of the interval";
  input Integer skip = 0 "Number of states passed over first (to continue a sequence)";
  output Real v[n] "v[k] = scale (2 s_(skip + k)/(2^31 - 1) - 1), s_k the k-th state after the seed";
protected
  Real s "Generator state";
algorithm
  s := seed;
  for k in 1:skip loop
    s := mod(16807*s, 2147483647);
  end for;
  v := zeros(n);
  for k in 1:n loop
    s := mod(16807*s, 2147483647);
    v[k] := scale*(2*s/2147483647 - 1);
  end for;
end uniformVector;
