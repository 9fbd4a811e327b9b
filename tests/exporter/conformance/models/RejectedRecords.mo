package RejectedRecords
  "Records (MLS 4.7): only public declarations, no input/output/flow elements; a record that
   breaks these rules is an error"

  record WithEquation
    Real a;
  equation
    a = 1; //! WithEquation
  end WithEquation;
end RejectedRecords;
