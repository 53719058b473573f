-- The block of examples/obstacle_c2.lua, jumped (thesis §2.5.5, Fig. 2-29): once the
-- body is at x = 4.1 m, from the next front lift-off, one cycle runs with the C2,n-1
-- offsets and torques of examples/jump.lua; the body rises higher in the next step
-- and the toes pass over the block. Jumps armed from 4.0 to 4.2 m clear it; from
-- 4.3 to 4.5 m (or at 3.8-3.9 m) it fails (measured with this model, docs/scenarios.md).
local s = base("obstacle_c2.lua")
s.description = "Closed-loop bound C2 jumps a 4 cm block at x = 4.8 m (§2.5.5)"
s.figure = "2-29"
s.params.jump_at_x_m = 4.1
s.params.jump_offset_front_m, s.params.jump_offset_back_m = 0.09, 0.05
s.params.jump_torque_front_nm, s.params.jump_torque_back_nm = -20, -50
return s
