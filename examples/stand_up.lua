-- Standing up (thesis §3.5, Fig. 3-14): lying on its belly with the legs homed
-- (phi_f = -90 deg, phi_b = 90 deg), the robot pushes down with both pairs, the back
-- legs with three times the front legs' torque, so that it pitches nose up and the
-- front legs clear the ground; it lands on its front legs with all four legs vertical
-- (scripts/stand_up.lua). The body starts on the ground: that is part of the
-- sequence, not a crash; summary.json's "posture" says whether it ended standing.
return {
  description = "Standing up from lying on the belly (Fig. 3-14)",
  figure = "3-14",  -- the thesis figure it reproduces (cited in plot titles)
  model = "models/scout2.lua",
  controller = "scripts/stand_up.lua",
  duration_s = 4,
  friction = 0.45,
  native = { motor_model = true, slip_prevention = true },
  initial = { height_m = 0.064, hip_deg = { front = -90, back = 90 } },  -- body 1 mm up
  params = {
    home_s = 0.5, push_s = 1.0, stand_s = 2.5,
    push_front_max_nm = 10, push_back_max_nm = 30, hold_max_nm = 35,
    kp_nm_per_rad = 300, kd_nms_per_rad = 5,
  },
  -- Standing on all four legs, vertical, on their stops (body centre at the leg's
  -- rest length). Tolerances: +-5 deg on the hips (the robot's servo overshoots by
  -- about 4 deg, Fig. 3-6), +-3 deg on pitch and roll, +-2 cm on height.
  final_posture = {
    height_m = 0.323, height_tol_m = 0.02, pitch_deg = 0, pitch_tol_deg = 3, roll_tol_deg = 3,
    hip_deg = { front = 0, back = 0 }, hip_tol_deg = 5, body_contact = false,
  },
}
