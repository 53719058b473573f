-- The open-loop bound driven by tests/data/scripts/random_push.lua (math.random).
local s = base("../../../examples/bound_open_loop.lua")
s.controller = "../scripts/random_push.lua"
s.duration_s = 2
return s
