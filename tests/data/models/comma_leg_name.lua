-- A leg whose name would break log.csv's header (a comma).
local m = base("../../../models/scout2_planar.lua")
m.legs[1].name = "front,left"
return m
