-- The open-loop bound C1 (examples/bound_open_loop.lua) on the thesis's 0.45 floor,
-- running over a slippery patch (friction 0.1, about wet ice) from x = 4 to 5.5 m,
-- slip prevention on: it clips the stance torques to the friction cone of the ground
-- under each toe (0.1 on the patch). summary.json's `terrain.patches` counts the
-- slips on the patch; examples/slippery_patch_no_prevention.lua is the same run
-- without slip prevention.
local s = base("bound_open_loop.lua")
s.description = "Open-loop bound C1 over a friction-0.1 patch, slip prevention on"
s.figure = ""
s.duration_s = 8
s.terrain = { { kind = "patch", x_m = 4, end_x_m = 5.5, friction = 0.1 } }
return s
