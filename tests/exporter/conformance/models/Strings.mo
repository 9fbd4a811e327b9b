package Strings "Conformance models for String values (sections 3.6.1, 3.7.1, 4.9)"
  model Values "String components whose values are known when the model is exported"
    String s "set by an equation";
    String t = "ab" + "cd" "concatenation in a binding";
    parameter String p = "x" "a String parameter";
    constant String c = "const" "a String constant";
    Boolean concatenated = s == "Testing modelica" "true";
    Boolean others = t == "abcd" and p == "x" and c <> "x" "true";
    Boolean ordered = "abc" < "abd" "lexicographic order";
    Boolean real6 = String(111.222) == "111.222" "6 significant digits";
    Boolean real4 = String(3.14159265, significantDigits = 4) == "3.142";
    Boolean formatted = String(5.2353535345, format = "2.6f") == "5.235354";
    Boolean integer = String(4711) == "4711";
    Boolean padded = String(1138, minimumLength = 6, leftJustified = false) == "  1138";
    Boolean boolean = String(true) + String(false) == "truefalse";
    Boolean wrong = String(2) == "2.0" "false: String(2) is 2";
  equation
    s = "Testing" + " " + "modelica";
    assert(s == "Testing modelica", "s is " + s);
    annotation(experiment(StopTime = 1));
  end Values;

  model OfVariables "String() of an Integer or Boolean variable compared with a text"
    Integer n = if time < 0.5 then 7 else 12 "changes at t = 0.5";
    Boolean b = time > 0.5 "changes at t = 0.5";
    Boolean isTwelve = String(n) == "12" "true after t = 0.5";
    Boolean notSeven = String(n) <> "7" "true after t = 0.5";
    Boolean isTrue = String(b) == "true" "true after t = 0.5";
    annotation(experiment(StopTime = 1));
  end OfVariables;

  // -------------------------------------------------- refused and rejected
  model RealOfVariable "String() of a Real variable compared: not translated"
    Real x = time;
  equation
    assert(String(x) <> "-1", "x is not -1");
  end RealOfVariable;

  model Changing "a String assigned in a when-clause and read: not translated"
    discrete String s;
    Boolean b = s == "tick";
  equation
    when sample(0, 0.5) then
      s = "tick";
    end when;
  end Changing;

  model NoEquation "a String variable needs an equation"
    String s;
  end NoEquation;

  model IntegerDigits "significantDigits only for a Real"
    Boolean b = String(3, significantDigits = 2) == "3";
  end IntegerDigits;
end Strings;
