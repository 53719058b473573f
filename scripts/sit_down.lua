-- Sitting down, the two ways of thesis §3.5, from standing on vertical legs. Each
-- leg is a PD servo on the sequence's target with the step's torque limit
-- (scripts/lib/sequence.lua). Hip angles phi, toe forward positive.
--   way 1 (Fig. 3-15), almost standing up reversed: lean to one end with
--     phi_f = phi_b = 15 deg (the back legs now point in, under the body); lean to the
--     other end with phi_f = -30 deg (the front legs in); bring the back legs to the
--     symmetric phi_b = 30 deg; then both pairs fold inwards together to the
--     horizontal, phi_f = -90 deg, phi_b = 90 deg, and the body comes down on them.
--   way 2 (Fig. 3-16): lean with phi_f = phi_b = 15 deg; then swing the front legs
--     forward slowly, the back ones fixed, until they lie along the body
--     (phi_f = 90 deg: the nose goes down); then the back legs move out to
--     phi_b = -90 deg, bringing the body back to zero pitch, resting on the ground
--     with its legs spread.
--
-- Parameters: way (1 or 2), stand_s, lean_s, step_s (each intermediate step), fold_s
-- (the last move), rest_s (hold at the end), max_nm, kp_nm_per_rad, kd_nms_per_rad.
-- Channels: step, target_<pair>_deg.
local sequence = require("sequence")

local C = {}
local seq

local function steps(p)
  local limit = { front = p.max_nm, back = p.max_nm }
  local lean = { name = "lean", dur_s = p.lean_s, front = 15, back = 15, max_nm = limit }
  local rest = { name = "rest", dur_s = p.rest_s, max_nm = limit }
  local stand = { name = "stand", dur_s = p.stand_s, max_nm = limit }
  if p.way == 1 then
    return { stand, lean,
             { name = "front in", dur_s = p.step_s, front = -30, max_nm = limit },
             { name = "back in", dur_s = p.step_s, back = 30, max_nm = limit },
             { name = "fold", dur_s = p.fold_s, front = -90, back = 90, max_nm = limit },
             rest }
  end
  return { stand, lean,
           { name = "front forward", dur_s = p.step_s, front = 90, max_nm = limit },
           { name = "back out", dur_s = p.fold_s, back = -90, max_nm = limit },
           rest }
end

---@param robot Robot
---@param p Params
function C.init(robot, p)
  assert(robot.legs.front and robot.legs.back, "sit_down.lua needs front and back pairs")
  assert(p.way == 1 or p.way == 2, "way must be 1 or 2 (got " .. tostring(p.way) .. ")")
  seq = sequence.new({ front = 0, back = 0 }, steps(p))
end

---@param robot Robot
---@param cmd Command
---@param p Params
function C.control(robot, cmd, p)
  seq:control(robot, cmd, p.kp_nm_per_rad, p.kd_nms_per_rad)
end

return C
