within ArmTracking.Neural.Functions;
function choleskySolve
  "Solution of A z = b for a symmetric positive-definite A by Cholesky factorisation A = L L' and two triangular substitutions, written with loops"
  input Real A[:, size(A, 1)] "Symmetric positive-definite matrix (only its lower triangle is read)";
  input Real b[size(A, 1)] "Right-hand side";
  output Real z[size(A, 1)] "Solution";
protected
  Integer n = size(A, 1) "Order of the system";
  Real L[size(A, 1), size(A, 1)] "Lower-triangular Cholesky factor";
  Real s "Running sum";
  Real w[size(A, 1)] "Solution of L w = b";
algorithm
  // zeros(size(A, 1), ...) rather than zeros(n, ...): the exporter asks sizes given through a
  // protected Integer (n = size(A, 1), valid per MLS 12.4.5) to be known at export.
  L := zeros(size(A, 1), size(A, 1));
  for j in 1:n loop
    s := A[j, j];
    for k in 1:j - 1 loop
      s := s - L[j, k]*L[j, k];
    end for;
    assert(s > 0, "choleskySolve: the matrix is not positive definite");
    L[j, j] := sqrt(s);
    for i in j + 1:n loop
      s := A[i, j];
      for k in 1:j - 1 loop
        s := s - L[i, k]*L[j, k];
      end for;
      L[i, j] := s/L[j, j];
    end for;
  end for;
  w := zeros(size(A, 1));
  for i in 1:n loop
    s := b[i];
    for k in 1:i - 1 loop
      s := s - L[i, k]*w[k];
    end for;
    w[i] := s/L[i, i];
  end for;
  z := zeros(size(A, 1));
  for i in n:-1:1 loop
    s := w[i];
    for k in i + 1:n loop
      s := s - L[k, i]*z[k];
    end for;
    z[i] := s/L[i, i];
  end for;
end choleskySolve;
