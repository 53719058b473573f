-- Test data: a leg longer than its rest length.
local s = base("../../../examples/bound_open_loop.lua")
s.initial.compression_m = { back = -0.01 }
return s
