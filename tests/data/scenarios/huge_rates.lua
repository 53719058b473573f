-- Test data: a start whose rates are out of range (each must be refused naming it).
local s = base("../../../examples/bound_open_loop.lua")
s.initial.hip_rate_degps = { front = 1e6 }
return s
