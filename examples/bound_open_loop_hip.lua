-- The hip-angle variant of the open-loop bound (thesis Fig. 2-18): in flight the
-- legs are servoed to fixed hip angles relative to the body (25 deg front, 20 deg
-- back), so the controller needs no body pitch at all. Stance torques as in C1.
-- Started at 0.5 m/s: from rest this variant lands and stands still (with the
-- calibrated pretension the legs of a robot at rest do not leave their stops, so no
-- stance is sensed and no torque is applied).
local s = base("bound_open_loop.lua")
s.description = "Open-loop bound with fixed hip touchdown angles (Fig. 2-18)"
s.figure = "2-18"
s.initial = { vx_mps = 0.5, hip_deg = { front = 25, back = 20 } }
s.params.angle_mode = "hip"
s.params.touchdown_front_deg, s.params.touchdown_back_deg = 25, 20
return s
