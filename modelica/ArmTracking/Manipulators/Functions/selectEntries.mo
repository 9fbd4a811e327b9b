within ArmTracking.Manipulators.Functions;
function selectEntries "Entries idx of a vector, in order"
  input Real v[:] "Vector";
  input Integer idx[:] "Indices";
  output Real w[size(idx, 1)] "w[i] = v[idx[i]]";
algorithm
  for i in 1:size(idx, 1) loop
    w[i] := v[idx[i]];
  end for;
end selectEntries;
