model EnumAttributeLiteral "an attribute name is not a literal (4.9.5.1)"
  type E = enumeration(low, max);
  E e = E.low;
end EnumAttributeLiteral;
