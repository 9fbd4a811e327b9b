within ArmTracking.Functions;
function pickAndPlace
  "Periodic C3 pick-and-place profile: returns {y, dy/dt, d2y/dt2, d3y/dt3} at time t (thesis gives no formula; this one is ours)"
  input Units.Time t "Time";
  input Real offset "Lower level (hold level of the 'place' phase)";
  input Real amplitude "Step between the two levels (upper level = offset + amplitude)";
  input Units.Time startTime "Time at which the periodic pattern starts (y = offset before)";
  input Units.Time holdTime "Duration of each hold phase ('horizontal part')";
  input Units.Time moveTime "Duration of each move phase ('vertical part')";
  input Units.Time blendTime "Duration of the smooth blend at each end of a move (limited to moveTime/2)";
  output Real y[4] "{position, velocity, acceleration, jerk} (velocity etc. per s, s2, s3)";
protected
  Real period "Period 2*(holdTime + moveTime)";
  Real tc "Time since startTime";
  Real tp "Time inside the current period";
  Real e "Time elapsed inside the current move";
  Real level "Level at the start of the current phase";
  Real sgn "+1 moving up, -1 moving down";
  Real moving "1 during a move, 0 during a hold";
  Real tb "Effective blend time";
  Real v "Cruise velocity amplitude/(moveTime - tb)";
  Real tau "Normalised blend time in [0,1]";
  Real tau2 "tau^2";
  Real tau3 "tau^3";
  Real pos "Distance travelled since the start of the move";
  Real vel "Speed";
  Real acc "Acceleration magnitude with sign of the up move";
  Real jerk "Jerk with sign of the up move";
algorithm
  // Phase pattern (after startTime, period 2*(holdTime+moveTime)):
  //   [0, hold)                 hold at offset
  //   [hold, hold+move)         move up by amplitude
  //   [hold+move, 2hold+move)   hold at offset+amplitude
  //   [2hold+move, period)      move down by amplitude
  // A move of size A over T = moveTime with blend Tb: cruise velocity v = A/(T - Tb);
  // blend-in (tau = elapsed/Tb):  vel = v*s(tau), s = 6tau^5 - 15tau^4 + 10tau^3,
  //                               pos = v*Tb*(tau^6 - 3tau^5 + 2.5tau^4);
  // cruise:                       pos = v*Tb/2 + v*(elapsed - Tb);
  // blend-out (tau = (T - elapsed)/Tb): pos = A - v*Tb*(tau^6 - 3tau^5 + 2.5tau^4), vel = v*s(tau).
  // s, s' and s'' vanish appropriately at tau = 0 and 1, so position is C3 (jerk continuous).
  period := 2*(holdTime + moveTime);
  level := offset;
  sgn := 1;
  moving := 0;
  e := 0;
  if t > startTime and period > 0 then
    tc := t - startTime;
    tp := tc - period*floor(tc/period);
    if tp < holdTime then
      level := offset;
    elseif tp < holdTime + moveTime then
      moving := 1;
      e := tp - holdTime;
      level := offset;
      sgn := 1;
    elseif tp < 2*holdTime + moveTime then
      level := offset + amplitude;
    else
      moving := 1;
      e := tp - 2*holdTime - moveTime;
      level := offset + amplitude;
      sgn := -1;
    end if;
  end if;
  pos := 0;
  vel := 0;
  acc := 0;
  jerk := 0;
  if moving > 0.5 then
    tb := min(max(blendTime, 0), 0.5*moveTime);
    v := amplitude/(moveTime - tb);
    if e < tb then
      tau := e/tb;
      tau2 := tau*tau;
      tau3 := tau2*tau;
      pos := v*tb*(tau3*tau3 - 3*tau3*tau2 + 2.5*tau2*tau2);
      vel := v*(6*tau3*tau2 - 15*tau2*tau2 + 10*tau3);
      acc := v/tb*30*tau2*(tau - 1)*(tau - 1);
      jerk := v/(tb*tb)*(120*tau3 - 180*tau2 + 60*tau);
    elseif e <= moveTime - tb then
      pos := 0.5*v*tb + v*(e - tb);
      vel := v;
      acc := 0;
      jerk := 0;
    else
      tau := (moveTime - e)/tb;
      tau2 := tau*tau;
      tau3 := tau2*tau;
      pos := amplitude - v*tb*(tau3*tau3 - 3*tau3*tau2 + 2.5*tau2*tau2);
      vel := v*(6*tau3*tau2 - 15*tau2*tau2 + 10*tau3);
      acc := -v/tb*30*tau2*(tau - 1)*(tau - 1);
      jerk := v/(tb*tb)*(120*tau3 - 180*tau2 + 60*tau);
    end if;
  end if;
  y := {level + sgn*pos, sgn*vel, sgn*acc, sgn*jerk};
end pickAndPlace;
