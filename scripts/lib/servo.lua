-- Servo helpers for hip control. Angles in rad, rates in rad/s, torques in N m.
local servo = {}

-- PD servo torque toward target_rad: kp (N m/rad) on the error, kd (N m s/rad) on
-- the rate error (target rate defaults to zero).
---@param target_rad number
---@param angle_rad number
---@param rate_radps number
---@param kp number N m/rad
---@param kd number N m s/rad
---@param target_rate_radps? number rad/s, default 0
---@return number torque_nm
function servo.pd(target_rad, angle_rad, rate_radps, kp, kd, target_rate_radps)
  return kp * (target_rad - angle_rad) + kd * ((target_rate_radps or 0) - rate_radps)
end

-- Hip torque that servoes the leg angle from the vertical (gamma = theta + phi) to
-- gamma_d_rad: kp on the true error gamma_d - gamma, kd on its rate
-- gamma_d_dot - (theta_dot + phi_dot); gamma_d_rate_radps defaults to 0 (a fixed
-- target). (A PD on the hip angle toward phi_d = gamma_d - theta that damps the raw hip
-- rate fights the target's own motion with the pitch and lands the leg short.)
---@param gamma_d_rad number leg angle wanted, from the vertical
---@param robot Robot
---@param leg LegView a leg or a pair
---@param kp number N m/rad
---@param kd number N m s/rad
---@param gamma_d_rate_radps? number rad/s, default 0
---@return number torque_nm
function servo.leg_pd(gamma_d_rad, robot, leg, kp, kd, gamma_d_rate_radps)
  return kp * (gamma_d_rad - leg.leg_angle_rad) +
         kd * ((gamma_d_rate_radps or 0) - robot.pitch_rate_radps - leg.hip_rate_radps)
end

-- Hip angle that puts the leg at leg_angle_rad from the vertical with the body
-- pitched by pitch_rad (thesis eq. 2-32, third line: phi = gamma - theta).
---@param leg_angle_rad number
---@param pitch_rad number
---@return number hip_angle_rad
function servo.hip_for_leg_angle(leg_angle_rad, pitch_rad)
  return leg_angle_rad - pitch_rad
end

-- x kept within [lo, hi].
---@param x number
---@param lo number
---@param hi number
---@return number
function servo.clamp(x, lo, hi)
  if x < lo then return lo end
  if x > hi then return hi end
  return x
end

return servo
