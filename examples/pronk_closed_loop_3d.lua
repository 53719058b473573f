-- The closed-loop pronk of examples/pronk_closed_loop.lua on the four-legged model,
-- unchanged: scripts/pronk.lua runs on the pairs (robot.legs.front is the front pair,
-- cmd.front.torque_nm is shared by its two legs). Measured (docs/results.md, "Pronk"):
-- at 0.6 m/s the four legs land within 20 ms with overlapping stances and |pitch|
-- stays under 5 deg for 11.2 s; then a front leg lands far behind and it fails at 12.3 s.
local s = base("pronk_closed_loop.lua")
s.description = "Closed-loop pronk in 3D (§3.3.2), designed here"
s.model = "models/scout2.lua"
return s
