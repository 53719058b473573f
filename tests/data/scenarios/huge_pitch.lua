-- Test data: a start pitched beyond a half turn.
local s = base("../../../examples/bound_open_loop.lua")
s.initial.pitch_deg = 1e308
return s
