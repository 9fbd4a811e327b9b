package Arrays "Conformance models for chapter 10 (arrays)"

  // ------------------------------------------- 10.5: subscripts from parameters
  model ParameterSubscript
    parameter Integer j = 2;
    parameter Integer n = 3;
    Real x[3] = {time, 2*time, 3*time};
    Real y = x[j];
    Real z = x[j + 1];
    Real w = x[n - j];
    Real u[2] = x[j - 1:j];
    Real v[2] = x[{n, j}];
  end ParameterSubscript;

  model ParameterSubscriptLeft "a parameter subscript on the left of an equation"
    parameter Integer j = 2;
    Real x[3];
  equation
    x[j] = time;
    x[1] = 1;
    x[3] = 3;
  end ParameterSubscriptLeft;

  model ParameterSubscriptMatrix
    parameter Integer r = 2;
    parameter Integer c = 1;
    Real A[2, 3] = [time, 2*time, 3*time; 4*time, 5*time, 6*time];
    Real a = A[r, c + 2];
    Real row[3] = A[r, :];
    Real col[2] = A[:, c];
  end ParameterSubscriptMatrix;

  model ParameterSubscriptAlgorithm
    parameter Integer j = 3;
    Real x[3] = {time, 2*time, 3*time};
    Real y;
    Real z[3];
  algorithm
    y := x[j];
    z := zeros(3);
    z[j - 1] := 10*time;
    for i in 1:3 loop
      z[i] := z[i] + x[4 - i];
    end for;
  end ParameterSubscriptAlgorithm;

  model VariableSubscriptAlgorithm "an Integer variable as a subscript in an algorithm"
    Integer k = if time < 0.5 then 1 else 3;
    Real x[3] = {time, 2*time, 3*time};
    Real y;
    Real z[3];
  algorithm
    y := x[k];
    z := {0, 0, 0};
    z[k] := 1;
  end VariableSubscriptAlgorithm;

  model VariableSubscriptEquation "a time-varying subscript in an equation"
    Integer k = if time < 0.5 then 1 else 3;
    Real x[3] = {time, 2*time, 3*time};
    Real y;
  equation
    y = x[k]; // refused
  end VariableSubscriptEquation;

  model SubscriptOutOfRange
    parameter Integer j = 4;
    Real x[3] = {time, 2*time, 3*time};
    Real y;
  equation
    y = x[j]; // out of range
  end SubscriptOutOfRange;

  model SubscriptOutOfRangeAlgorithm
    parameter Integer j = 2;
    Real x[3] = {time, 2*time, 3*time};
    Real y;
  algorithm
    y := x[j - 2]; // out of range
  end SubscriptOutOfRangeAlgorithm;

  model SliceOutOfRange
    parameter Integer j = 3;
    Real x[3] = {time, 2*time, 3*time};
    Real y[2] = x[j:j + 1]; // out of range
  end SliceOutOfRange;

  // ------------------------------------------------------------ 10.1 declarations
  type Vec3 = Real[3];

  model DeclarationForm1 "C[n, m] x is C x[n, m]"
    Real[2, 3] A = [1, 2, 3; 4, 5, 6]*time;
    Real B[2, 3] = A;
  end DeclarationForm1;

  model ArrayType "an array type: its dimensions follow the component's"
    Vec3 v = {1, 2, 3}*time;
    Vec3 w[2] = {{1, 2, 3}, {4, 5, 6}}*time;
  end ArrayType;

  model EmptyArray "10.7: arrays with a dimension of size zero"
    parameter Integer n = 0;
    Real x[n];
    Real s = sum(x) + time;
    Real p = product(x) + time;
    Integer k = size(x, 1);
  end EmptyArray;

  // ---------------------------------------------------------- 10.4 constructors
  model Constructors
    Real v[3] = {1, 2, 3}*time;
    Real M[2, 2] = {{1, 2}, {3, 4}}*time;
    Real c[4] = {i^2 for i in 1:4}*time;
    Real d[3] = {2*x for x in {1.5, -1, 4}}*time;
    Real e[4] = {r for r in 1.0:1.5:5.5}*time;
  end Constructors;

  model SeveralIterators
    Real T[3, 2] = {i - j for i in 1:2, j in 1:3}*time; // several iterators
  end SeveralIterators;

  model Ranges
    Real a[5] = (1:5)*time;
    Real b[4] = (1:2:7)*time;
    Real c[5] = (5:-1:1)*time;
    Real d[3] = (0.0:0.5:1.0)*time;
    Real e[0] = 3:2;
    Real n = size(e, 1) + time;
  end Ranges;

  model Concatenation
    Real a[5] = cat(1, {1, 2}, {3, 4, 5})*time;
    Real B[2, 3] = cat(2, [1; 2], [3, 4; 5, 6])*time;
    Real C[3, 2] = cat(1, [1, 2], [3, 4; 5, 6])*time;
    Real D[2, 3] = [[1, 2; 3, 4], {5, 6}]*time;
    Real E[3, 2] = [1, 2; 3, 4; 5, 6]*time;
    Real F[1, 3] = [1, 2, 3]*time;
    Real G[3, 1] = [1; 2; 3]*time;
    Real H[3, 2] = [{1, 2, 3}, {4, 5, 6}]*time;
  end Concatenation;

  // --------------------------------------------------------------- 10.5 indexing
  model Slicing
    Real x[5] = {1, 2, 3, 4, 5}*time;
    Real A[3, 3] = [1, 2, 3; 4, 5, 6; 7, 8, 9]*time;
    Real a[2] = x[2:3];
    Real b[3] = x[{5, 1, 3}];
    Real c[3] = x[1:2:5];
    Real col[3] = A[:, 2];
    Real row[3] = A[3];
    Real S[2, 2] = A[2:3, {1, 3}];
    Real R[1, 3] = A[1:1, :];
  end Slicing;

  model EndInSubscripts
    Real x[5] = {1, 2, 3, 4, 5}*time;
    parameter Integer v[3] = {3, 1, 2};
    Real A[2, 3] = [1, 2, 3; 4, 5, 6]*time;
    Real a = x[end];
    Real b[3] = x[end - 2:end];
    Real c = A[end, end - 1];
    Real d = x[v[end]];
  end EndInSubscripts;

  model IndexedAssignment "10.5: the right side and the indices are evaluated first"
    Real v[3];
    Real w[3];
    Real x[2];
  algorithm
    v := {1, 2, 3}*time;
    v[{1, 1}] := {2, 3}*time;
    w := {1, 2, 3};
    w[{3, 1}] := {w[1], w[3]}*time;
    x := {1, 2};
    x := [0, 1; 1, 0]*x*time;
  end IndexedAssignment;

  // ------------------------------------------------- 10.3 built-in array functions
  model SizeFunctions
    Real A[4, 1, 6];
    Integer n1 = size(A, 1);
    Integer n3 = size(A, 3);
    Integer s[3] = size(A);
    Integer nd = ndims(A);
  equation
    A = fill(time, 4, 1, 6);
  end SizeFunctions;

  model SpecialConstructors
    Real F[2, 3] = fill(time, 2, 3);
    Real Z[2] = zeros(2) .+ time;
    Real O[3] = ones(3)*time;
    Real I[3, 3] = identity(3)*time;
    Real D[3, 3] = diagonal({1, 2, 3})*time;
    Real L[5] = linspace(0, 1, 5)*time;
  end SpecialConstructors;

  model DimensionConversion
    Real A[1, 1] = [2]*time;
    Real s = scalar(A);
    Real v[3] = vector([1; 2; 3])*time;
    Real M[3, 1] = matrix({1, 2, 3})*time;
  end DimensionConversion;

  model Reductions
    Real x[4] = {3, -1, 4, 1.5}*(1 + time);
    Real A[2, 2] = [1, 2; 3, 4]*(1 + time);
    Real s = sum(x);
    Real sA = sum(A);
    Real p = product(x);
    Real mn = min(x);
    Real mx = max(A);
    Real m2 = min(time, 0.5);
    Real M2 = max(1 - time, 0.25);
  end Reductions;

  model ReductionExpressions "10.3.4.1: sum(e for i in r) and friends"
    Real s = sum(i^2 for i in 1:4)*time;
    Real p = product(i for i in 1:5)*time;
    Real mx = max(sin(i) for i in 1:5)*time;
    Real mn = min(i*(i - 3) for i in 1:5)*time;
    Real e = sum(i for i in 1:0) + time;
  end ReductionExpressions;

  model MatrixFunctions
    Real A[2, 3] = [1, 2, 3; 4, 5, 6]*time;
    Real At[3, 2] = transpose(A);
    Real c[3] = cross({1, 0, 0}, {0, 1, 0}*time);
    Real O[2, 3] = outerProduct({1, 2}, {1, 2, 3})*time;
    Real S[2, 2] = symmetric([1, 2; 3, 4])*time;
    Real K[3, 3] = skew({1, 2, 3})*time;
  end MatrixFunctions;

  // ------------------------------------------------------------ 10.6 operators
  model MatrixProducts
    Real A[2, 3] = [1, 2, 3; 4, 5, 6];
    Real B[3, 2] = [1, 0; 0, 1; 1, 1]*time;
    Real x[3] = {1, -1, 2}*time;
    Real y[2] = {2, 3};
    Real Ax[2] = A*x;
    Real yA[3] = y*A;
    Real xx = x*x;
    Real AB[2, 2] = A*B;
    Real yAx = y*A*x;
  end MatrixProducts;

  model ElementwiseOperators
    Real a[3] = {1, 2, 3}*(1 + time);
    Real b[3] = {4, 5, 6};
    Real sum_[3] = a + b;
    Real diff[3] = a - b;
    Real neg[3] = -a;
    Real prod[3] = a .* b;
    Real quot[3] = a ./ b;
    Real pow[3] = a .^ 2;
    Real pw2[3] = 2 .^ a;
    Real sadd[3] = a .+ 1;
    Real ssub[3] = 1 .- a;
    Real smul[3] = 2*a;
    Real sdiv[3] = a/2;
    Real sdiv2[3] = 6 ./ a;
    Real M[2, 2] = [1, 2; 3, 4] .* [time, 1; 1, time];
  end ElementwiseOperators;

  model VectorizedBuiltins "built-in scalar functions applied elementwise (10.6.12)"
    Real x[3] = {0.1, 0.2, 0.3}*(1 + time);
    Real s[3] = sin(x);
    Real e[3] = exp(x);
    Real a[3] = abs(-x);
    Real q[3] = sqrt(x);
  end VectorizedBuiltins;

  model ScalarPlusArray "10.6.2: a + b needs size(a) = size(b)"
    Real a[3] = {1, 2, 3}*time;
    Real b[3] = a + 1; // scalar + array
  end ScalarPlusArray;

  model ScalarMinusArray "10.6.2: a - b needs size(a) = size(b)"
    Real a[3] = {1, 2, 3}*time;
    Real b[3] = 1 - a; // scalar - array
  end ScalarMinusArray;

  model SizeMismatch
    Real a[3] = {1, 2, 3}*time;
    Real b[2] = {1, 2};
    Real c[3] = a + b; // sizes differ
  end SizeMismatch;

  model MatrixPower "10.6.8: A^n of a square matrix"
    Real A[2, 2] = [1, 1; 0, 1];
    Real P[2, 2] = A^3*time; // matrix power
  end MatrixPower;

  // --------------------------------------------------- 10.6.1 array equations
  model ArrayEquations
    Real A[2, 2] = [2, 1; 1, 3];
    Real b[2] = {1, 2}*time;
    Real x[2];
    Real y[3];
    Real z[2, 2];
  equation
    A*x = b;
    y = {1, 2, 3}*time;
    transpose(z) = [1, 2; 3, 4]*time;
  end ArrayEquations;

  model ArrayStates "der() of an array, an array of states"
    Real x[3](each start = 1, each fixed = true);
    parameter Real k[3] = {1, 2, 3};
  equation
    der(x) = -k .* x;
  end ArrayStates;

  model ForEquations
    parameter Integer n = 4;
    Real x[n];
    Real y[n];
    Real M[2, 3];
  equation
    for i in 1:n loop
      x[i] = i*time;
    end for;
    y[1] = time;
    for i in 2:n loop
      y[i] = y[i - 1] + x[i];
    end for;
    for i in 1:2, j in 1:3 loop
      M[i, j] = 10*i + j*time;
    end for;
  end ForEquations;

  model RunTimeSubscriptOutOfRange "a run-time subscript outside 1..size in an algorithm"
    Integer k = if time < 0.5 then 2 else 0;
    Real x[3] = {1, 2, 3}*time;
    Real y;
  algorithm
    y := x[k]; // k = 0 after t = 0.5
  end RunTimeSubscriptOutOfRange;

  model LoopBoundParameter "a for-loop bound that is a tunable parameter"
    parameter Integer n = 3;
    Real x[3];
  algorithm
    x := zeros(3);
    for i in 1:n loop
      x[i] := i*time;
    end for;
  end LoopBoundParameter;

end Arrays;
