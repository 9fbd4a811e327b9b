package Colon "Conformance models for section 10.1 (':' dimensions) and 10.5 (':' subscripts)"
  model Declarations "sizes taken from the binding or an array attribute"
    Real x[:] = {1, 2, 3}*time;
    parameter Integer m[:, :] = [1, 2; 3, 4; 5, 6];
    Real y[:] = x[2:end];
    Real c[:] = m[:, 2]*time;
    Real w[:](start = {1, 1}) = {x[1], -x[1]};
    Integer n = size(x, 1) + 10*size(m, 1) + 100*size(m, 2) + 1000*size(w, 1);
    annotation(experiment(StopTime = 1));
  end Declarations;

  model FunctionInput "an input of flexible size, sized by each call"
    function weighted
      input Real u[:];
      output Real s;
    algorithm
      s := 0;
      for k in 1:size(u, 1) loop
        s := s + k*u[k];
      end for;
    end weighted;
    Real a = weighted({1, 2, 3}*time);
    Real b = weighted({4, 5}*time);
    annotation(experiment(StopTime = 1));
  end FunctionInput;

  // ----------------------------------------------------------- to be rejected
  model NoBinding "the size of ':' cannot come from an equation"
    Real x[:];
  equation
    x = {1, 2};
  end NoBinding;
end Colon;
