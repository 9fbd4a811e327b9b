package UnsupportedRecord "A valid record: refused as unsupported, not as an error"

  record Point
    Real a;
    Real b = 2;
  end Point;
end UnsupportedRecord;
