package Functions "Conformance models for chapter 12 (functions)"

  // ------------------------------------------------ 12.4.6 / 12.2: sizes from inputs
  function ramp "v[i] = i*x, the size given by an Integer input"
    input Integer n;
    input Real x;
    output Real v[n];
  algorithm
    for i in 1:n loop
      v[i] := i*x;
    end for;
  end ramp;

  function powers "a protected work array sized by an input"
    input Integer n;
    input Real x;
    output Real s;
  protected
    Real w[n];
  algorithm
    for i in 1:n loop
      w[i] := x^i;
    end for;
    s := sum(w);
  end powers;

  function reversed "output sized by size() of an input array"
    input Real a[:];
    output Real b[size(a, 1)];
  algorithm
    for i in 1:size(a, 1) loop
      b[i] := a[size(a, 1) + 1 - i];
    end for;
  end reversed;

  function differences "output one shorter than the input"
    input Real a[:];
    output Real d[size(a, 1) - 1];
  algorithm
    for i in 1:size(a, 1) - 1 loop
      d[i] := a[i + 1] - a[i];
    end for;
  end differences;

  function constant_vector "inlined (one assignment), the size from an input"
    input Integer n;
    input Real x;
    output Real v[n];
  algorithm
    v := fill(x, n);
  end constant_vector;

  model SizeFromLiteral
    Real y[3] = ramp(3, time);
  end SizeFromLiteral;

  model SizeFromParameter
    parameter Integer p = 4;
    Real y[p] = ramp(p, time);
    Real z[2*p - 1] = ramp(2*p - 1, 2*time);
  end SizeFromParameter;

  model ProtectedSized
    Real s = powers(3, 1 + time);
  end ProtectedSized;

  model SizeOfInputArray
    Real b[4] = reversed({time, 2*time, 3*time, 4*time});
    Real d[3] = differences({time, time^2, time^3, time^4});
  end SizeOfInputArray;

  model InlinedSized
    parameter Integer m = 2;
    Real v[3] = constant_vector(3, time);
    Real w[m] = constant_vector(m, -time);
  end InlinedSized;

  model SizeFromVariable "the size of a result from a time-varying argument"
    Integer k = if time < 0.5 then 2 else 3;
    Real y = sum(ramp(k, time)); // refused here
  end SizeFromVariable;

  // ------------------------------------------------------------ 12.2: recursion
  function fact
    input Integer n;
    output Integer f;
  algorithm
    f := if n <= 1 then 1 else n*fact(n - 1);
  end fact;

  function fib
    input Integer n;
    output Integer f;
  algorithm
    if n < 2 then
      f := n;
    else
      f := fib(n - 1) + fib(n - 2);
    end if;
  end fib;

  function power "x^n by recursion on n"
    input Real x;
    input Integer n;
    output Real y;
  algorithm
    y := if n == 0 then 1 else x*power(x, n - 1);
  end power;

  function sumTo "a[1] + ... + a[k], recursion with a run-time subscript"
    input Real a[:];
    input Integer k;
    output Real s;
  algorithm
    s := if k == 0 then 0 else a[k] + sumTo(a, k - 1);
  end sumTo;

  function isEven
    input Integer n;
    output Boolean b;
  algorithm
    b := if n == 0 then true else isOdd(n - 1); // mutual recursion
  end isEven;

  function isOdd
    input Integer n;
    output Boolean b;
  algorithm
    b := if n == 0 then false else isEven(n - 1);
  end isOdd;

  function total "recursion on ever shorter arrays"
    input Real a[:];
    output Real s;
  algorithm
    s := if size(a, 1) == 1 then a[1] else a[1] + total(a[2:end]); // shrinking
  end total;

  model FactorialConstant
    Real y = fact(5)*time;
  end FactorialConstant;

  model FactorialParameter
    parameter Integer m = 6;
    Real y = fact(m) + time;
  end FactorialParameter;

  model FactorialRunTime
    Integer k = integer(4*time) + 1;
    Real y = fact(k);
  end FactorialRunTime;

  model Fibonacci
    Integer k = integer(10*time);
    Real y = fib(k);
    Real y10 = fib(10) + time;
  end Fibonacci;

  model RecursivePower
    Real y = power(1 + time, 3);
    Real s = sumTo({time, 2*time, 3*time}, 3);
  end RecursivePower;

  model RecursionInAlgorithm
    Real y;
    Real s;
  algorithm
    y := fact(integer(3 + time)) + power(2, 3);
    s := sumTo({1, 2, 3, 4}*time, 2);
  end RecursionInAlgorithm;

  model MutualRecursion
    Boolean b = isEven(integer(10*time));
  end MutualRecursion;

  model ShrinkingRecursion
    Real s = total({time, 2*time, 3*time});
  end ShrinkingRecursion;

  // ------------------------------------------- 10.5 in functions: run-time subscripts
  function pick "a[k] with k an input: a subscript known only at run time"
    input Real a[:];
    input Integer k;
    output Real y;
  protected
    Real t;
  algorithm
    t := a[k];
    y := t;
  end pick;

  function pick_inline
    input Real a[:];
    input Integer k;
    output Real y;
  algorithm
    y := a[k];
  end pick_inline;

  function put "b = a with b[k] = v"
    input Real a[:];
    input Integer k;
    input Real v;
    output Real b[size(a, 1)];
  algorithm
    b := a;
    b[k] := v;
  end put;

  model FunctionSubscripts
    parameter Integer j = 2;
    Integer k = if time < 0.5 then 1 else 3;
    Real x[3] = {time, 10*time, 100*time};
    Real y1 = pick(x, j);
    Real y2 = pick(x, k);
    Real y3 = pick_inline(x, j + 1);
    Real b[3] = put(x, k, -1);
  end FunctionSubscripts;

  function outOfRange
    input Real a[3];
    output Real y;
  algorithm
    y := a[4]; // out of range
  end outOfRange;

  model FunctionSubscriptOutOfRange
    Real y = outOfRange({time, 2, 3}) + 0*time;
  end FunctionSubscriptOutOfRange;

end Functions;
