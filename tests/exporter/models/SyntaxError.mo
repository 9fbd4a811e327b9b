model SyntaxError "missing semicolon on line 5"
  Real x(start = 1, fixed = true);
equation
  der(x) = -x
  x = 3;
end SyntaxError;
