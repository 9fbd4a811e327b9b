model EnumUnspecified "enumeration(:) (4.9.5.4) is not translated"
  type E = enumeration(:);
  Real x = 1;
end EnumUnspecified;
