within ArmTracking.Manipulators.Functions;
function dhTransform
  "Homogeneous transform A = Rz(theta) Tz(d) Tx(a) Rx(alpha) of one link, standard Denavit-Hartenberg"
  input Real theta(unit="rad") "Joint angle";
  input Real d(unit="m") "Link offset";
  input Real a(unit="m") "Link length";
  input Real alpha(unit="rad") "Link twist";
  output Real A[4, 4] "Pose of the link's frame in the previous frame";
protected
  Real ct = cos(theta);
  Real st = sin(theta);
  Real ca = cos(alpha);
  Real sa = sin(alpha);
algorithm
  A := [ct, -st*ca, st*sa, a*ct;
        st, ct*ca, -ct*sa, a*st;
        0, sa, ca, d;
        0, 0, 0, 1];
end dhTransform;
