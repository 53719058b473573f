-- Closed-loop bound C2 with realistic sensing (thesis §3.3.3, Fig. 3-12): as
-- examples/bound_closed_loop.lua, but the controller reads the sensor model, so its
-- touchdown angles depend on the poor forward-speed estimate of eq. 2-27. Thesis: the
-- robot keeps running, but unsteadily.
local s = base("bound_closed_loop.lua")
s.description = "Closed-loop bound C2 with the sensor model (Fig. 3-12)"
s.figure = "3-12"
s.native.sensor_model = true
s.native.sensor_seed = 1
return s
