package FunctionClasses "Functions that extend others (12.2, 7.1), short function classes,
  functions named through a component (5.3.2), external functions (12.9)"

  partial function Unary "the interface: one input, one output"
    input Real u;
    output Real y;
  end Unary;

  function Affine "extends the interface: y = a*u + b"
    extends Unary;
    input Real a = 2;
    input Real b = 1;
  protected
    Real t;
  algorithm
    t := a*u;
    y := t + b;
  end Affine;

  function Shifted = Affine(b = 5) "a short class of a function with a new default: b = 5";

  function Twice "extends a non-partial function and adds nothing"
    extends Affine(a = 3);
  end Twice;

  model Tool "holds a local function"
    function scale
      input Real x;
      output Real z;
    algorithm
      z := 4*x;
    end scale;
  end Tool;

  function Sine "a built-in function through external \"builtin\""
    input Real x;
    output Real y;
    external "builtin" y = sin(x);
  end Sine;

  function Cubic "C code of the Include annotation: y = x^3 + n"
    input Real x;
    input Integer n;
    output Real y;
    external "C" y = fc_cubic(x, n) annotation(Include =
      "static double fc_cubic(double x, int n) { return x*x*x + n; }");
  end Cubic;

  function Halves "an output through a pointer argument: h = x/2"
    input Real x;
    output Real h;
    external "C" fc_half(x, h) annotation(Include =
      "static void fc_half(double x, double *h) { *h = x/2; }");
  end Halves;

  function FromLibrary "C code in a library: not in the FMU"
    input Real x;
    output Real y;
    external "C" y = fc_lib(x) annotation(Library = "fclib");
  end FromLibrary;

  model Calls
    Real y1 = Affine(time) "2 t + 1";
    Real y2 = Affine(time, b = 0) "2 t";
    Real y3 = Shifted(time) "2 t + 5";
    Real y4 = Twice(time) "3 t + 1";
    Tool tool;
    Real y5 = tool.scale(time) "4 t";
    Real y6 = Sine(time);
    Real y7 = Cubic(time, 2);
    Real y8 = Halves(time);
  end Calls;

  model UsesLibrary
    Real y = FromLibrary(time); // library function
  end UsesLibrary;

  model ParameterFromC "a parameter bound to a C function call is refused"
    parameter Real p = Cubic(1, 1); // C call in a parameter
    Real y = p*time;
  end ParameterFromC;

end FunctionClasses;
