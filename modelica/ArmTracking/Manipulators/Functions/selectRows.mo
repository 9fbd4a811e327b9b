within ArmTracking.Manipulators.Functions;
function selectRows "Rows idx of a matrix, in order"
  input Real M[:, :] "Matrix";
  input Integer idx[:] "Row indices";
  output Real R[size(idx, 1), size(M, 2)] "R[i, :] = M[idx[i], :]";
algorithm
  for i in 1:size(idx, 1) loop
    for j in 1:size(M, 2) loop
      R[i, j] := M[idx[i], j];
    end for;
  end for;
end selectRows;
