-- A closed-loop pronk on the planar model (thesis §3.3.2; the controller is designed
-- here, scripts/pronk.lua): both pairs land within a few ms, stances overlap, the body
-- stays within a few degrees of level. Dropped from 0.36 m (toes about 3.7 cm up) at
-- 0.6 m/s; motor model and slip prevention on, friction 0.45. Set the speed with
-- --set desired_speed_mps=V: the controller moves toward it at accel_mps2.
-- Measured (docs/results.md, "Pronk"): at 0.6 m/s it pronks the whole 15 s; the
-- parameters were found by a random search at that speed and it does NOT hold at the
-- other speeds of 0.3-1.0 m/s (it fails within 1-9 s).
return {
  description = "Closed-loop pronk (§3.3.2), designed here",
  model = "models/scout2_planar.lua",
  controller = "scripts/pronk.lua",
  duration_s = 15,
  friction = 0.45,
  native = { motor_model = true, slip_prevention = true },
  initial = { height_m = 0.36, vx_mps = 0.6, hip_deg = { front = 0, back = 0 } },
  params = {
    desired_speed_mps = 0.6, accel_mps2 = 0.5,
    -- flight: Raibert placement, hop-height offset, the touchdown split that lands both
    k_x_s = 0.19, max_correction_m = 0.05, offset_m = 0.0025, stance_guess_s = 0.15,
    k_hop_m_per_mps = 0.017, max_hop_m = 0.03, liftoff_vz_mps = 0.84,
    predict_gain = 1, sync_gain = 1, max_split_deg = 12.8, min_split_angle_deg = 8,
    hip_front_m = 0.3, hip_back_m = -0.3,
    kp_nm_per_rad = 212, kd_nms_per_rad = 6.8,
    -- stance: thrust with speed and hop-height feedback, pitch servo
    thrust_nm = 2.9, kv_nms_per_m = 51.4, k_hop_nms_per_m = 37.7, thrust_until_deg = -23.4,
    kp_pitch_nm_per_rad = 92.4, kd_pitch_nms_per_rad = 12.3, pitch_d_deg = 0.69,
    sweep_limit_deg = 35,
    contact_margin_m = 0.003,  -- a toe this close to the ground counts as down
  },
}
