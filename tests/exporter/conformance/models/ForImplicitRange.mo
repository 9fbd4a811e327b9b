model ForImplicitRange "8.3.2.2: for i loop, the range deduced from the subscripts"
  Real x[3];
equation
  for i loop
    x[i] = i*time; // implicit range
  end for;
end ForImplicitRange;
