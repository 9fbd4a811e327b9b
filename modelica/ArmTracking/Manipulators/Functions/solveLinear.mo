within ArmTracking.Manipulators.Functions;
function solveLinear
  "Solution x of A x = b by Gaussian elimination with partial pivoting (a singular A stops the simulation with a message)"
  input Real A[:, size(A, 1)] "Square matrix";
  input Real b[size(A, 1)] "Right-hand side";
  output Real x[size(A, 1)] "Solution";
protected
  Integer n = size(A, 1);
  Real M[size(A, 1), size(A, 1) + 1] "Augmented matrix";
  Integer p "Pivot row";
  Real f;
  Real t;
algorithm
  for i in 1:n loop
    for j in 1:n loop
      M[i, j] := A[i, j];
    end for;
    M[i, n + 1] := b[i];
  end for;
  for k in 1:n loop
    p := k;
    for i in k + 1:n loop
      if abs(M[i, k]) > abs(M[p, k]) then
        p := i;
      end if;
    end for;
    assert(abs(M[p, k]) > 1e-14, "solveLinear: the matrix is singular (a singular configuration of the manipulator?)");
    if p <> k then
      for j in k:n + 1 loop
        t := M[k, j];
        M[k, j] := M[p, j];
        M[p, j] := t;
      end for;
    end if;
    for i in k + 1:n loop
      f := M[i, k]/M[k, k];
      for j in k:n + 1 loop
        M[i, j] := M[i, j] - f*M[k, j];
      end for;
    end for;
  end for;
  for i in n:-1:1 loop
    t := M[i, n + 1];
    for j in i + 1:n loop
      t := t - M[i, j]*x[j];
    end for;
    x[i] := t/M[i, i];
  end for;
end solveLinear;
