model Arrays "array constructors and matrix algebra, all values exact"
  parameter Real W[3,2] = [1, 2; 3, 4; 5, 6];
  parameter Real v[2] = {1, -1};
  Real Wv[3] "W*v";
  Real WtW[2,2] "transpose(W)*W";
  Real Wt[2,3];
  Real F[2,3];
  Real Z[2,2];
  Real O[3];
  Real I3[3,3];
  Real s "sum(W)";
  Real sI "sum(identity(3)) + sum(ones(3)) + sum(zeros(2,2))";
  Real x(start = 1, fixed = true);
  Real xv[3] "W*v scaled by a state";
equation
  der(x) = -x;
  Wv = W*v;
  WtW = transpose(W)*W;
  Wt = transpose(W);
  F = fill(2.5, 2, 3);
  Z = zeros(2, 2) + 3*identity(2);
  O = ones(3)*x;
  I3 = identity(3);
  s = sum(W);
  sI = sum(identity(3)) + sum(ones(3)) + sum(zeros(2, 2));
  xv = x*(W*v);
end Arrays;
