package RejectedRecords
  "Records (MLS 4.7): only public declarations, no input/output/flow elements. The exporter
   does not translate records, but one that breaks these rules is an error first"

  record WithEquation
    Real a;
  equation
    a = 1; //! WithEquation
  end WithEquation;
end RejectedRecords;
