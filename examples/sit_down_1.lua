-- Sitting down, way 1 (thesis §3.5, Fig. 3-15), from standing on vertical legs,
-- almost standing up reversed: lean with phi_f = phi_b = 15 deg, bring the front legs
-- in (phi_f = -30 deg), the back legs to the symmetric phi_b = 30 deg, then fold both
-- pairs inwards to the horizontal, phi_f = -90 deg, phi_b = 90 deg
-- (scripts/sit_down.lua). The body resting on the ground at the end is the
-- sequence's goal, not a crash; summary.json's "posture" says whether it got there.
return {
  description = "Sitting down, way 1 (Fig. 3-15)",
  figure = "3-15",  -- the thesis figure it reproduces (cited in plot titles)
  model = "models/scout2.lua",
  controller = "scripts/sit_down.lua",
  duration_s = 6,
  friction = 0.45,
  native = { motor_model = true, slip_prevention = true },
  initial = { hip_deg = { front = 0, back = 0 } },
  params = {
    way = 1,
    stand_s = 0.5, lean_s = 0.5, step_s = 1.0, fold_s = 1.5, rest_s = 2.0,
    max_nm = 35, kp_nm_per_rad = 300, kd_nms_per_rad = 5,
  },
  -- Resting on the belly (body centre at half the body's height), level, at the
  -- thesis's final hip angles. Tolerances: +-5 deg on the hips (the robot's servo
  -- overshoots by about 4 deg, Fig. 3-6), +-3 deg on pitch and roll, +-1 cm on height.
  final_posture = {
    height_m = 0.063, height_tol_m = 0.01, pitch_deg = 0, pitch_tol_deg = 3, roll_tol_deg = 3,
    hip_deg = { front = -90, back = 90 }, hip_tol_deg = 5, body_contact = true,
  },
}
