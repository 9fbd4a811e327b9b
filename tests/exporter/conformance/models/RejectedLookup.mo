package RejectedLookup
  "Name lookup (MLS 5.3): each invalid model beside a valid neighbour"
  constant Real k = 2.0;

  encapsulated model SealedUser
    Real y = k * time; //! LookupOutsideEncapsulated
  end SealedUser;

  model OpenUser
    Real y = k * time;
  end OpenUser;

  model LookupOutsideEncapsulated
    SealedUser u;
  end LookupOutsideEncapsulated;

  model LookupThroughEnclosingClass
    OpenUser u;
  end LookupThroughEnclosingClass;

  model Holder "a model, not a package"
    Real x = 2.0;
    model Inner
      Real y = time;
    end Inner;
  end Holder;

  package Shelf
    model Inner
      Real y = time;
    end Inner;
  end Shelf;

  model LookupInsideModel
    Holder.Inner i; //! LookupInsideModel
  end LookupInsideModel;

  model LookupInsidePackage
    Shelf.Inner i;
  end LookupInsidePackage;

  partial package Draft
    constant Real c = 45.2;
  end Draft;

  package Final
    constant Real c = 45.2;
  end Final;

  model LookupInsidePartial
    Real y = Draft.c * time; //! LookupInsidePartial
  end LookupInsidePartial;

  model LookupInsideComplete
    Real y = Final.c * time;
  end LookupInsideComplete;

  model Gain
    Real y = 3 * time;
  end Gain;

  model ComponentHidesClass
    Gain a; //! ComponentHidesClass
    Real Gain = 1;
  end ComponentHidesClass;

  model ComponentBesideClass
    Gain a;
    Real gain = 1;
  end ComponentBesideClass;
end RejectedLookup;
