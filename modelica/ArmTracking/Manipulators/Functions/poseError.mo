within ArmTracking.Manipulators.Functions;
function poseError
  "Pose error of T from Td in the base frame: {position Td - T, orientation 0.5 (n x nd + s x sd + a x ad)} (Siciliano et al., Robotics, 2009, eq 3.85)"
  input Real Td[4, 4] "Wanted pose";
  input Real T[4, 4] "Present pose";
  output Real e[6] "Error {position (m), orientation (rad)}";
protected
  Real eo[3];
algorithm
  eo := 0.5*(cross({T[1, 1], T[2, 1], T[3, 1]}, {Td[1, 1], Td[2, 1], Td[3, 1]})
    + cross({T[1, 2], T[2, 2], T[3, 2]}, {Td[1, 2], Td[2, 2], Td[3, 2]})
    + cross({T[1, 3], T[2, 3], T[3, 3]}, {Td[1, 3], Td[2, 3], Td[3, 3]}));
  e := {Td[1, 4] - T[1, 4], Td[2, 4] - T[2, 4], Td[3, 4] - T[3, 4], eo[1], eo[2], eo[3]};
end poseError;
