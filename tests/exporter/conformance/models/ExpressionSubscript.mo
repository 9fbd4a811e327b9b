model ExpressionSubscript "10.5: (a*a)[:, j], indexing a general expression in parentheses"
  Real A[2, 2] = [1, 2; 3, 4]*time;
  Real c[2] = (A*A)[:, 2];
  Real d = (A*A)[2, 1] + ({time, 2*time})[2];
end ExpressionSubscript;
