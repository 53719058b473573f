-- Test data: a pitch rate beyond 3600 deg/s.
local s = base("../../../examples/bound_open_loop.lua")
s.initial.pitch_rate_degps = 5000
return s
