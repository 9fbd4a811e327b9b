within ArmTracking.Manipulators.Functions;
function uniformWeights
  "Reproducible pseudo-random matrix: rows x cols values of uniformVector(rows cols, seed, scale), row by row"
  input Integer rows(min=1) "Number of rows";
  input Integer cols(min=1) "Number of columns";
  input Integer seed(min=1) "Seed, 1 <= seed < 2^31 - 1";
  input Real scale "Half-width of the interval";
  output Real w[rows, cols] "w[i, j] = uniformVector(rows cols, seed, scale)[(i - 1) cols + j]";
protected
  Real v[rows*cols] "The values in row order";
algorithm
  v := uniformVector(rows*cols, seed, scale);
  w := zeros(rows, cols);
  for i in 1:rows loop
    for j in 1:cols loop
      w[i, j] := v[(i - 1)*cols + j];
    end for;
  end for;
end uniformWeights;
