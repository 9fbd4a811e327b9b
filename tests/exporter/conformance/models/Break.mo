package Break "Section 11.2.4: break leaves the innermost for- or while-loop; it is not
  allowed outside a loop"
  model InnerLoop "break in the inner of two loops, after a relation on a run-time subscript"
    Integer x[3, 3] = {{4, 9, 2}, {6, 2, 8}, {1, 4, 8}};
    Integer first[3] "the first element of each row above 5";
  algorithm
    for j in 1:3 loop
      first[j] := 0;
      for k in 1:3 loop
        if x[j, k] > 5 then
          first[j] := x[j, k];
          break;
        end if;
      end for;
    end for;
  end InnerLoop;

  model Outside "break outside any loop: must be refused"
    Real y;
  algorithm
    y := time;
    break;
  end Outside;
end Break;
