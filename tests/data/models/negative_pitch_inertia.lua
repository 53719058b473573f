-- The planar model with a negative pitch inertia and a negative hip limit.
local m = base("../../../models/scout2_planar.lua")
m.body.inertia_kgm2.pitch = -1
return m
