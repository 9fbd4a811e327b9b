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

end Arrays;
