-- The planar model with a negative hip limit (in degrees, as the file gives it).
local m = base("../../../models/scout2_planar.lua")
m.legs[1].hip_limit_deg = -10
return m
