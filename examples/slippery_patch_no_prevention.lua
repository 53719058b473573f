-- examples/slippery_patch.lua without slip prevention: the stance torques are what
-- C1 commands, and on the friction-0.1 patch the toes slide (summary.json:
-- `terrain.patches[1].slip_events`, `slip_distance_m`).
local s = base("slippery_patch.lua")
s.description = "Open-loop bound C1 over a friction-0.1 patch, slip prevention off"
s.native.slip_prevention = false
return s
