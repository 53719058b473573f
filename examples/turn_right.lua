-- Turning right while bounding (thesis §2.5.7, §3.4; Figs. 2-32, 2-33, 3-13): the 3D
-- open-loop bound of examples/bound_3d.lua; at t = 3 s, in its steady gait, the
-- stance torques of the left legs (the outer side) become 50 % larger for 11
-- strides (Fig. 3-13: "a ninety degree turn in 11 steps"), then it bounds straight
-- on its new heading. Leg synchronisation is suspended during the turn (it would
-- take away the very left-right difference the turn asks for). The log has the path
-- (x, y), yaw_deg and roll_deg; summary.json's "heading" has the turn's figures.
local s = base("turn_left.lua")
s.description = "Bounding turn to the right, 50 % more stance torque on the outer side (Fig. 3-13)"
s.figure = "3-13"
s.events = { { t_s = 3, set = { turn_direction = "right" } } }
return s
