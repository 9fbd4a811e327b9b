model Elsewhen
  discrete Real n(start = 0, fixed = true);
equation
  when time >= 0.5 then
    n = 1;
  elsewhen time >= 0.8 then
    n = 2;
  end when;
end Elsewhen;
