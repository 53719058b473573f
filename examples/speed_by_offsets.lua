-- Forward speed controlled by the touchdown angle (thesis §2.5.3, Fig. 2-26): the
-- closed-loop bound of examples/bound_closed_loop.lua (stance torques -40 / -10 N m,
-- motor model and slip prevention on, started as C1 until 3 s) with the offsets a
-- stepped up every 3 s from 3 s. Thesis: steady speeds 1.1, 0.9, 0.7, 0.6 and
-- 0.5 m/s, pitch amplitude shrinking as the offsets grow. The thesis does not give
-- its offsets; these steps of the C2 offsets (0.07 / 0.04 m) are the ones that give
-- its speeds in this model (a steady run at each offset, docs/results.md).
local s = base("bound_closed_loop.lua")
s.description = "Closed-loop bound, speed stepped by touchdown offsets (Fig. 2-26)"
s.figure = "2-26"
s.duration_s = 18
local steps = { -0.025, 0.01, 0.05, 0.07, 0.09 }  -- m, added to both offsets
for i, d in ipairs(steps) do
  local set = { offset_front_m = 0.07 + d, offset_back_m = 0.04 + d }
  if i == 1 then  -- from the switch to C2 at 3 s
    for k, v in pairs(set) do s.events[1].set[k] = v end
  else
    table.insert(s.events, { t_s = 3 * i, set = set })
  end
end
return s
