-- A push on the closed-loop bound C2 (examples/bound_closed_loop.lua): at t = 7 s, in
-- steady running, 100 N forward on the body centre for 0.1 s (10 N s, about 0.4 m/s
-- on the 23 kg robot). summary.json's `push` says whether the gait came back within
-- tolerance of its pre-push speed and pitch amplitude, and after how many steps
-- (docs/scenarios.md, "Pushes"). Vary it: --set push.force_n=300, push.direction_deg=180.
local s = base("bound_closed_loop.lua")
s.description = "Closed-loop bound C2 pushed forward at t = 7 s"
s.figure = ""
s.duration_s = 11
s.push = { t_s = 7, force_n = 100, duration_s = 0.1, direction_deg = 0 }
return s
