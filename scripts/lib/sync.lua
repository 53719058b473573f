-- Leg synchronisation (thesis §3.2, eq. 3-1). On the robot the two legs of a pair
-- must work as the planar model's one leg; a PD on their difference takes torque
-- from the leg that runs ahead,
--   delta_tau = Kp delta_phi + Kd delta_phidot,
-- "so that they always work together". Ahead means further along, or faster, in the
-- direction the pair is being driven (the sign of the sum of the two torques). The
-- reduction never reverses the leader's torque: it slows the leader, it does not
-- pull it back. Angles in rad, torques in N m.
local sync = {}

-- a, b: the pair's two leg views; ta, tb: their torques. kp in N m/rad, kd in
-- N m s/rad. Returns the two torques and delta_tau (Kp dphi + Kd dphidot, a minus b).
---@param a Leg
---@param b Leg
---@param ta number N m
---@param tb number N m
---@param kp number N m/rad
---@param kd number N m s/rad
---@return number ta_nm
---@return number tb_nm
---@return number delta_tau_nm
function sync.pair(a, b, ta, tb, kp, kd)
  local d = kp * (a.hip_angle_rad - b.hip_angle_rad) + kd * (a.hip_rate_radps - b.hip_rate_radps)
  local drive = ta + tb
  if drive == 0 or d == 0 then return ta, tb, d end
  if (drive > 0) == (d > 0) then  -- a is ahead
    local t = ta - d
    if (t > 0) ~= (ta > 0) then t = 0 end
    return t, tb, d
  end
  local t = tb + d                 -- b is ahead
  if (t > 0) ~= (tb > 0) then t = 0 end
  return ta, t, d
end

return sync
