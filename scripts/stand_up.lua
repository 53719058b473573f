-- Standing up (thesis §3.5, Fig. 3-14). The robot lies on its belly with its legs
-- homed (phi_f = -90 deg, phi_b = 90 deg: the front legs point back under the body,
-- the back legs forward). Both pairs then push down, the front legs turning toe
-- forward (counter-clockwise seen from the left) and the back legs toe backward,
-- the back legs with the larger torque, so that the body pitches nose up and the
-- front legs clear the ground; the robot lands on its front legs with all four legs
-- vertical. Each leg is a PD servo on the sequence's target with the step's torque
-- limit (scripts/lib/sequence.lua).
--
-- Parameters: home_s (hold the homed legs), push_s (the push, a ramp to vertical
-- legs), stand_s (hold), push_front_max_nm, push_back_max_nm, hold_max_nm,
-- kp_nm_per_rad, kd_nms_per_rad.
-- Channels: step (1 homed, 2 push, 3 stand), target_<pair>_deg.
local sequence = require("sequence")

local C = {}
local seq

---@param robot Robot
---@param p Params
function C.init(robot, p)
  assert(robot.legs.front and robot.legs.back, "stand_up.lua needs front and back pairs")
  local hold = { front = p.hold_max_nm, back = p.hold_max_nm }
  seq = sequence.new({ front = -90, back = 90 }, {
    { name = "homed", dur_s = p.home_s, max_nm = hold },
    { name = "push", dur_s = p.push_s, front = 0, back = 0,
      max_nm = { front = p.push_front_max_nm, back = p.push_back_max_nm } },
    { name = "stand", dur_s = p.stand_s, max_nm = hold },
  })
end

---@param robot Robot
---@param cmd Command
---@param p Params
function C.control(robot, cmd, p)
  seq:control(robot, cmd, p.kp_nm_per_rad, p.kd_nms_per_rad)
end

return C
