package RecordInnerElement "Record elements cannot be inner or outer (4.7): refused at parse"
  record R
    inner Real a = 1; // inner in a record
  end R;

  model UsesR
    R r;
  end UsesR;
end RecordInnerElement;
