model EnumDuplicateLiteral "the literals of an enumeration are distinct (4.9.5)"
  type E = enumeration(one, two, one);
  E e = E.two;
end EnumDuplicateLiteral;
