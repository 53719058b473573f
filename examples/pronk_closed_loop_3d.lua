-- The closed-loop pronk of examples/pronk_closed_loop.lua on the four-legged model,
-- unchanged: scripts/pronk.lua runs on the pairs (robot.legs.front is the front pair,
-- cmd.front.torque_nm is shared by its two legs). Asked for 0.5 m/s (it starts at 0.6
-- and slows at 0.05 m/s^2). Measured (docs/results.md, "Pronk"): at 0.4-1.0 m/s the
-- four legs pronk the 15 s; at 0.3 m/s it fails at 8.6 s.
local s = base("pronk_closed_loop.lua")
s.description = "Closed-loop pronk in 3D (§3.3.2), designed here"
s.model = "models/scout2.lua"
s.params.desired_speed_mps = 0.5
-- Tuned for this model (hill climbs at 0.5-0.7 and 0.8-1.0 m/s, docs/results.md): with
-- the planar values it fails at 0.6-0.8 m/s.
local tuned = {
  k_hop_m_per_mps_fast = 0.0195,
  k_hop_nms_per_m_fast = 36.4478,
  k_x_s = 0.1691,
  k_x_s_fast = 0.2371,
  kd_nms_per_rad = 9.3854,
  kd_nms_per_rad_fast = 7.2587,
  kd_pitch_nms_per_rad_fast = 14.4223,
  kp_nm_per_rad = 196.6194,
  kp_nm_per_rad_fast = 198.5426,
  kp_pitch_nm_per_rad = 87.0625,
  kp_pitch_nm_per_rad_fast = 84.6964,
  kv_nms_per_m = 42.2377,
  kv_nms_per_m_fast = 81.7097,
  max_split_deg_fast = 16.3062,
  offset_m = 0.003,
  offset_m_fast = 0.0041,
  pitch_d_deg_fast = 1.0207,
  thrust_nm_fast = 2.3248,
}
for k, v in pairs(tuned) do s.params[k] = v end
return s
