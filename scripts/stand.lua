-- Hold every hip at a fixed angle with a PD servo: the robot stands (or, dropped,
-- lands and stands). Works for any model.
-- Parameters: hip_deg (target for every leg), kp_nm_per_rad, kd_nms_per_rad.
local servo = require("servo")
local units = require("units")

local C = {}

---@param robot Robot
---@param cmd Command
---@param p Params
function C.control(robot, cmd, p)
  local target = p.hip_deg * units.deg
  for _, leg in ipairs(robot.each) do
    cmd[leg.name].torque_nm = servo.pd(target, leg.hip_angle_rad, leg.hip_rate_radps,
                                       p.kp_nm_per_rad, p.kd_nms_per_rad)
  end
end

return C
