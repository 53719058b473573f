-- Sitting down, way 2 (thesis §3.5, Fig. 3-16), from standing on vertical legs:
-- lean with phi_f = phi_b = 15 deg, swing the front legs slowly forward (the nose
-- goes down) until they lie along the body (phi_f = 90 deg), then move the back legs
-- out to phi_b = -90 deg: the body comes back to zero pitch and rests on the ground
-- with the legs spread (scripts/sit_down.lua). The body resting on the ground at the
-- end is the sequence's goal, not a crash; summary.json's "posture" says whether it
-- got there.
local s = base("sit_down_1.lua")
s.description = "Sitting down, way 2 (Fig. 3-16)"
s.figure = "3-16"
s.params.way = 2
s.final_posture.hip_deg = { front = 90, back = -90 }
return s
