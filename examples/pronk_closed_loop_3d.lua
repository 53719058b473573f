-- The closed-loop pronk of examples/pronk_closed_loop.lua on the four-legged model,
-- unchanged: scripts/pronk.lua runs on the pairs (robot.legs.front is the front pair,
-- cmd.front.torque_nm is shared by its two legs). Asked for 0.5 m/s (it starts at 0.6
-- and slows at 0.05 m/s^2). Measured (docs/results.md, "Pronk"): at 0.4, 0.5, 0.9 and
-- 1.0 m/s the four legs pronk the 15 s; at 0.3 m/s it fails at 7.3 s, at 0.6 and 0.7
-- m/s at 3.4 s, at 0.8 m/s at 12.2 s.
local s = base("pronk_closed_loop.lua")
s.description = "Closed-loop pronk in 3D (§3.3.2), designed here"
s.model = "models/scout2.lua"
s.params.desired_speed_mps = 0.5
return s
