-- Test data: a start no pose can have (a hip turned 1e308 degrees made ODE abort).
local s = base("../../../examples/bound_open_loop.lua")
s.initial.hip_deg = { front = 1e308, back = 15 }
return s
