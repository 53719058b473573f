-- Raibert foot placement for a bounding pair (thesis eqs. 2-32 to 2-34).
-- The centre of mass travels about xdot * Ts during a stance of Ts, so a toe placed
-- xdot*Ts/2 ahead of the hip keeps the speed; x_offset moves it further ahead to
-- slow down (and to store more energy in the spring for hopping height).
local raibert = {}

-- Forward distance of the toe from the hip at touchdown, m.
--   speed_mps: forward speed; stance_s: expected stance time (the previous one);
--   offset_m: x_offset = k_x (xdot - xdot_d) + a.
---@param speed_mps number
---@param stance_s number
---@param offset_m number
---@return number toe_ahead_m
function raibert.toe_ahead_m(speed_mps, stance_s, offset_m)
  return speed_mps * stance_s / 2 + offset_m
end

-- Leg angle from the vertical that puts the toe x_m ahead of the hip for a leg of
-- length l_m (eq. 2-32, second line). Clamped to a reachable angle.
---@param x_m number
---@param l_m number
---@return number leg_angle_rad
function raibert.leg_angle_rad(x_m, l_m)
  local r = x_m / l_m
  if r > 0.95 then r = 0.95 elseif r < -0.95 then r = -0.95 end
  return math.atan(r, math.sqrt(1 - r * r))
end

-- x_offset of eq. 2-34.
---@param k_x number s (m per m/s)
---@param speed_mps number
---@param desired_mps number
---@param a_m number m
---@return number offset_m
function raibert.offset_m(k_x, speed_mps, desired_mps, a_m)
  return k_x * (speed_mps - desired_mps) + a_m
end

return raibert
