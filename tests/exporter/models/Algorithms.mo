package Algorithms
  function matmul "C = A*B by loops"
    input Real A[:, :];
    input Real B[:, :];
    output Real C[size(A, 1), size(B, 2)];
  algorithm
    for i in 1:size(A, 1) loop
      for j in 1:size(B, 2) loop
        C[i, j] := 0;
        for k in 1:size(A, 2) loop
          C[i, j] := C[i, j] + A[i, k]*B[k, j];
        end for;
      end for;
    end for;
  end matmul;
  function clampSum "sum of elements clamped to [lo, hi], with if"
    input Real u[:];
    input Real lo;
    input Real hi;
    output Real y;
  algorithm
    y := 0;
    for i in 1:size(u, 1) loop
      if u[i] < lo then
        y := y + lo;
      elseif u[i] > hi then
        y := y + hi;
      else
        y := y + u[i];
      end if;
    end for;
  end clampSum;
  function polar "two outputs"
    input Real x;
    input Real y;
    output Real r;
    output Real phi;
  algorithm
    r := sqrt(x^2 + y^2);
    phi := atan2(y, x);
  end polar;
  model UseFunctions
    parameter Real A[2,3] = [1, 2, 3; 4, 5, 6];
    parameter Real B[3,2] = [1, -1; 0, 2; 3, 1];
    Real C[2,2];
    Real cs;
    Real r;
    Real phi;
    Real x(start = 0, fixed = true);
  equation
    der(x) = 1;
    C = matmul(A, B*x);
    cs = clampSum({-3*x, x, 5*x}, -1, 2);
    (r, phi) = polar(1 + x, 2*x);
  end UseFunctions;
  model ModelAlgorithm "algorithm section in a model, with for and if"
    Real x(start = 0, fixed = true);
    Real acc "sum of k*x, k = 1..4";
    Real sgn "-1 before t = 0.5, 1 after";
    Real sq "sum of k^2*x for k = 2..3";
  equation
    der(x) = 1;
  algorithm
    acc := 0;
    for k in 1:4 loop
      acc := acc + k*x;
    end for;
    if time > 0.5 then
      sgn := 1;
    else
      sgn := -1;
    end if;
    sq := 0;
    for k in 1:3 loop
      if k > 1 then
        sq := sq + k^2*x;
      end if;
    end for;
  end ModelAlgorithm;
end Algorithms;
