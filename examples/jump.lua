-- Jumping over an obstacle (thesis §2.5.5, Fig. 2-29): the closed-loop bound of
-- examples/bound_closed_loop.lua; for the cycle before the jump, from the first front
-- lift-off after t = 5 s, the offsets and stance torques are those of C2,n-1
-- (0.09 / 0.05 m, -20 / -50 N m), which store more energy in the springs. Thesis: the
-- body rises about 9 cm higher in the next step and returns to steady running within
-- about five steps.
local s = base("bound_closed_loop.lua")
s.description = "Closed-loop bound with a jump at t = 5 s (Fig. 2-29)"
s.figure = "2-29"
s.params.jump_at_s = 5
s.params.jump_offset_front_m, s.params.jump_offset_back_m = 0.09, 0.05
s.params.jump_torque_front_nm, s.params.jump_torque_back_nm = -20, -50
return s
