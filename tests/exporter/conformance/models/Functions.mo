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

  function zerosOfLocal "a protected Integer bound to the size of an input sizes zeros()"
    input Real a[:];
    output Real s;
  protected
    Integer n = size(a, 1);
    Real z[size(a, 1)];
  algorithm
    z := zeros(n);
    s := sum(z + a) + n;
  end zerosOfLocal;

  function zerosOfAssignedLocal "the same local, but assigned in the algorithm"
    input Real a[:];
    output Real s;
  protected
    Integer n = size(a, 1);
    Real z[size(a, 1)];
  algorithm
    n := n + 0;
    z := zeros(n); // refused here
    s := sum(z) + n;
  end zerosOfAssignedLocal;

  model SizeFromLocal
    Real y = zerosOfLocal({time, 2*time, 3*time});
  end SizeFromLocal;

  model SizeFromAssignedLocal
    Real y = zerosOfAssignedLocal({time, 2*time, 3*time});
  end SizeFromAssignedLocal;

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

  // ----------------------------------------- 12.4.1 positional and named arguments
  function affine "a*x + b + c (inlined: one assignment)"
    input Real x;
    input Real a;
    input Real b = 1;
    input Real c = 2*a "a default that uses another input";
    output Real y;
  algorithm
    y := a*x + b + c;
  end affine;

  function affine_c "the same through a C function"
    input Real x;
    input Real a;
    input Real b = 1;
    input Real c = 2*a;
    output Real y;
  protected
    Real t;
  algorithm
    t := a*x;
    y := t + b + c;
  end affine_c;

  model Arguments
    Real p1 = affine(time, 2, 3, 4);
    Real p2 = affine(x = time, a = 2, b = 3, c = 4);
    Real p3 = affine(time, c = 4, a = 2, b = 3);
    Real d1 = affine(time, 2);
    Real d2 = affine(time, 2, c = 0);
    Real d3 = affine(time, a = 3, b = -1);
    Real q1 = affine_c(time, 2, 3, 4);
    Real q2 = affine_c(time, c = 4, a = 2, b = 3);
    Real q3 = affine_c(time, 2);
    Real q4 = affine_c(time, a = 3, c = 1);
  end Arguments;

  model ArgumentTwice
    Real y = affine(time, 2, a = 3); // twice
  end ArgumentTwice;

  model UnknownArgument
    Real y = affine(time, 2, d = 3); // no such input
  end UnknownArgument;

  model MissingArgument
    Real y = affine(time); // a missing
  end MissingArgument;

  model TooManyArguments
    Real y = affine(time, 1, 2, 3, 4); // too many
  end TooManyArguments;

  // --------------------------------------------------- 12.4.3 multiple outputs
  function polar "two outputs"
    input Real x;
    input Real y;
    output Real r;
    output Real phi;
  algorithm
    r := sqrt(x^2 + y^2);
    phi := atan2(y, x);
  end polar;

  function stats "three outputs, one of them an array"
    input Real v[:];
    output Real mean;
    output Real range[2];
    output Integer n;
  algorithm
    n := size(v, 1);
    mean := sum(v)/n;
    range := {min(v), max(v)};
  end stats;

  model MultipleOutputs
    Real r;
    Real phi;
    Real m;
    Real rng[2];
    Real m2;
    Real rng2[2];
    Real first;
    Real a;
    Real b;
    Integer n;
  equation
    (r, phi) = polar(1 + time, 1);
    (m, rng, n) = stats({time, 2, -1});
    (m2, rng2) = stats({1, 2, 3 + time}); // the list truncated: n dropped
    first = polar(3, 4*time) + 1;
  algorithm
    (a, b) := polar(time, 1 + time);
  end MultipleOutputs;

  // -------------------------------------------------- 12.4.6 automatic vectorization
  function sq
    input Real x;
    output Real y;
  algorithm
    y := x^2;
  end sq;

  function add
    input Real e1;
    input Real e2;
    output Real sum1;
  algorithm
    sum1 := e1 + e2;
  end add;

  function clip "not inlined"
    input Real x;
    input Real lo;
    input Real hi;
    output Real y;
  algorithm
    y := x;
    if y < lo then
      y := lo;
    elseif y > hi then
      y := hi;
    end if;
  end clip;

  function norm1 "a vector function"
    input Real v[:];
    output Real n;
  algorithm
    n := 0;
    for i in 1:size(v, 1) loop
      n := n + abs(v[i]);
    end for;
  end norm1;

  model Vectorized
    Real s[3] = sq({1, 2, 3}*time);
    Real a[3] = add(1, {1, 2, 3}*time);
    Real b[2, 2] = add([1, 2; 3, 4], [10, 20; 30, 40]*time);
    Real c[4] = clip({-2, 0.2, 0.7, 3}*time, 0, 0.5);
    Real n[2] = norm1([1, -2; -3, 4]*time);
  end Vectorized;

  model VectorizedSizeMismatch
    Real a[3] = add({1, 2}, {1, 2, 3}*time); // sizes differ
  end VectorizedSizeMismatch;

  // ----------------------------------------- chapter 11 statements in function bodies
  function collatz "while loop: steps of the Collatz sequence from n"
    input Integer n;
    output Integer steps;
  protected
    Integer k;
  algorithm
    k := n;
    steps := 0;
    while k <> 1 loop
      if mod(k, 2) == 0 then
        k := div(k, 2);
      else
        k := 3*k + 1;
      end if;
      steps := steps + 1;
    end while;
  end collatz;

  function firstAbove "for with break: first index with v[i] > x, 0 if none"
    input Real v[:];
    input Real x;
    output Integer i;
  algorithm
    i := 0;
    for k in 1:size(v, 1) loop
      if v[k] > x then
        i := k;
        break;
      end if;
    end for;
  end firstAbove;

  function signum "if/elseif/else with return"
    input Real x;
    output Integer s;
  algorithm
    s := 0;
    if x > 0 then
      s := 1;
      return;
    elseif x < 0 then
      s := -1;
      return;
    end if;
    s := 0;
  end signum;

  function sumOdd "for with a step range and nested loops"
    input Integer n;
    output Integer s;
  algorithm
    s := 0;
    for i in 1:2:n loop
      for j in 1:i loop
        s := s + 1;
      end for;
    end for;
  end sumOdd;

  function integerArithmetic "Integer division gives a Real; div, mod, rem"
    input Integer a;
    input Integer b;
    output Real q;
    output Integer d;
    output Integer m;
    output Integer r;
  algorithm
    q := a/b;
    d := div(a, b);
    m := mod(a, b);
    r := rem(a, b);
  end integerArithmetic;

  model Statements
    Integer n = integer(1 + 26*time);
    Real c = collatz(n);
    Real f = firstAbove({0.1, 0.4, 0.6, 0.9}, time);
    Real sg = signum(time - 0.5);
    Real so = sumOdd(integer(1 + 6*time));
    Real q;
    Integer d;
    Integer m;
    Integer r;
  equation
    (q, d, m, r) = integerArithmetic(-7, 2);
  end Statements;

  function callInWhile "a non-inlined function in a while condition"
    input Real x;
    output Integer n;
  algorithm
    n := 0;
    while clip(x - n, 0, 10) > 0.5 loop
      n := n + 1;
    end while;
  end callInWhile;

  model CallInWhileCondition
    Real n = callInWhile(2.2 + time);
  end CallInWhileCondition;

  // --------------------------------------- 12.4.4 bindings of outputs and locals
  function bindings "outputs and locals initialized by bindings at every call"
    input Real x;
    output Real y = w + 1 "uses a local bound after it";
    output Real z;
  protected
    Real w = 2*x;
    Real acc = 0;
  algorithm
    acc := acc + x;
    z := acc + y;
  end bindings;

  function noAlgorithm "an output given only by its binding"
    input Real x;
    output Real y = 3*x + 1;
  end noAlgorithm;

  model Bindings
    Real y;
    Real z;
    Real u = noAlgorithm(time);
  equation
    (y, z) = bindings(time);
  end Bindings;

  function assignsInput
    input Real x;
    output Real y;
  algorithm
    x := 2*x; // assigns an input
    y := x;
  end assignsInput;

  model AssignInput
    Real y = assignsInput(time);
  end AssignInput;

  function flexible
    input Real x;
    output Real v[:]; // flexible size
  algorithm
    v := {x, x};
  end flexible;

  model FlexibleOutput
    Real v[2] = flexible(time);
  end FlexibleOutput;

  function vec3
    input Real a[3];
    output Real s;
  algorithm
    s := sum(a);
  end vec3;

  model DeclaredSizeMismatch
    Real s = vec3({1, 2}*time); // wrong size
  end DeclaredSizeMismatch;

  // ---------------------------------------------------- calls between functions
  function matvec
    input Real A[:, :];
    input Real x[size(A, 2)];
    output Real y[size(A, 1)];
  algorithm
    for i in 1:size(A, 1) loop
      y[i] := 0;
      for j in 1:size(A, 2) loop
        y[i] := y[i] + A[i, j]*x[j];
      end for;
    end for;
  end matvec;

  function quadratic "x' A x through another function"
    input Real A[:, :];
    input Real x[size(A, 1)];
    output Real q;
  protected
    Real Ax[size(A, 1)];
  algorithm
    Ax := matvec(A, x);
    q := x*Ax;
  end quadratic;

  model NestedCalls
    Real A[2, 3] = [1, 2, 3; 4, 5, 6];
    Real y[2] = matvec(A, {1, -1, 2}*time);
    Real q = quadratic([2, 1; 1, 3], {1, time});
    Real s = sq(sq(1 + time)) + affine(sq(time), 2);
  end NestedCalls;

  model InlinedDerivative "der() of an inlined function call"
    Real x(start = 1, fixed = true);
    Real y = sq(x);
    Real dy = der(y);
  equation
    der(x) = -x;
  end InlinedDerivative;

  model EmptyCall "a function call as an equation (12.4.7)"
    Real y = time;
  equation
    sq(time); // empty call
  end EmptyCall;

  model RunTimeSubscriptOutOfRange "a run-time subscript outside 1..size in a function"
    Integer k = if time < 0.5 then 2 else 4;
    Real y = pick({1, 2, 3}*time, k);
  end RunTimeSubscriptOutOfRange;

  function doubled "2 x, in a loop (compiled as a function of its own)"
    input Real x[2];
    output Real y[2];
  algorithm
    for i in 1:2 loop
      y[i] := 2*x[i];
    end for;
  end doubled;

  function stepped "a function whose body calls another function"
    input Real x[2];
    output Real y[2];
  algorithm
    for i in 1:2 loop
      y[i] := 2*x[i] + sum(doubled(x)) - 2*(x[1] + x[2]) + 1;
    end for;
  end stepped;

  function guardedStep "an if-expression whose branch calls a function that calls another"
    input Real q0[2];
    input Real tol;
    output Real q[2];
  protected
    Real err;
  algorithm
    q := q0;
    err := abs(q[1]) + abs(q[2]);
    q := if err > tol then q + stepped(q) else q;
  end guardedStep;

  model GuardedNestedCall "the branch's condition belongs to the caller, not to stepped's body"
    Real q[2] = guardedStep({time, 1}, 1.5);
  end GuardedNestedCall;

end Functions;
