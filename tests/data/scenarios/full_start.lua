-- Test data: every field of the start, within range.
local s = base("../../../examples/bound_open_loop.lua")
s.initial = { x_m = 0.5, height_m = 0.6, pitch_deg = 2, vx_mps = 1.1, vy_mps = -0.2,
              pitch_rate_degps = -150, hip_deg = { front = 22, back = 18 },
              hip_rate_degps = { front = 100, back = -50 },
              compression_m = { front = 0.01 }, length_rate_mps = { front = -0.5 } }
return s
