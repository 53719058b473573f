-- Pronking (thesis §3.3.2, Figs. 3-9 to 3-11): the open-loop controller with the
-- front touchdown angle smaller than the back one (16 deg front, 22 deg back) and the
-- bounding torques (-10 / -40 N m), slip prevention and motor model on. Thesis: all
-- legs in unison, overlapping stances, body pitch always positive, one cycle about
-- 0.33 s, less pitching than the bound. Not reproduced here (docs/results.md).
local s = base("bound_open_loop.lua")
s.description = "Pronk by open-loop control (Figs. 3-9 to 3-11)"
s.figure = "3-9 to 3-11"
s.initial.hip_deg = { front = 16, back = 22 }
s.params.touchdown_front_deg, s.params.touchdown_back_deg = 16, 22
return s
