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
  // every range starts at a literal 1 and every conditional only assigns: the form the
  // independent front end checks
  M := zeros(size(A, 1), size(A, 1) + 1);
  for i in 1:n loop
    for j in 1:n loop
      M[i, j] := A[i, j];
    end for;
    M[i, n + 1] := b[i];
  end for;
  for k in 1:n loop
    p := k;
    for i in 1:n loop
      if i > k and abs(M[i, k]) > abs(M[p, k]) then
        p := i;
      end if;
    end for;
    assert(abs(M[p, k]) > 1e-14, "solveLinear: the matrix is singular (a singular configuration of the manipulator?)");
    for j in 1:n + 1 loop
      t := M[k, j];
      M[k, j] := M[p, j];
      M[p, j] := t;
    end for;
    for i in 1:n loop
      f := if i > k then M[i, k]/M[k, k] else 0;
      for j in 1:n + 1 loop
        M[i, j] := M[i, j] - f*M[k, j];
      end for;
    end for;
  end for;
  x := zeros(size(A, 1));
  for ii in 1:n loop
    t := M[n + 1 - ii, n + 1];
    for j in 1:n loop
      t := t - (if j > n + 1 - ii then M[n + 1 - ii, j]*x[j] else 0);
    end for;
    x[n + 1 - ii] := t/M[n + 1 - ii, n + 1 - ii];
  end for;
end solveLinear;
