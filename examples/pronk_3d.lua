-- Pronking on the four-legged model (thesis §3.3.2, Figs. 3-9 to 3-11) with the
-- pronk controller of examples/pronk.lua, unchanged: scripts/bound_open_loop.lua
-- is a planar script for a front and a back leg, and runs here on the pair views
-- (robot.legs.front is the front pair; cmd.front.torque_nm is shared by its two
-- legs, so each leg gets half of the -10 / -40 N m). Touchdown angles 16 deg front,
-- 22 deg back. Thesis: all four legs in unison, overlapping stances, body pitch
-- always positive, a cycle of about 0.33 s. As in the planar model (docs/results.md)
-- this does not appear here: the left and right legs move in unison, but front and
-- back keep bounding. Started at 0.6 m/s: from rest the robot lands and stands, as
-- the planar one does (its legs never leave their stops, so no stance is sensed).
local s = base("pronk.lua")
s.description = "Pronk in 3D with the open-loop pronk controller (Figs. 3-9 to 3-11)"
s.figure = "3-9 to 3-11"
s.model = "models/scout2.lua"
s.initial.vx_mps = 0.6
return s
