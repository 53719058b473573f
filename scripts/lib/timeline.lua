-- Timelines of timed changes: a list of keyframes { t_s = ..., <name> = value, ... }
-- sorted by time. value_at(t) gives every named value at time t, either held from
-- the latest keyframe (step) or interpolated linearly to the next one (ramp).
---@alias TimelineMode "step"|"ramp"

---@class Timeline
---@field frames table[] keyframes `{ t_s = ..., <name> = value }`, in time order
---@field mode TimelineMode
local timeline = {}
timeline.__index = timeline

-- A timeline of `keyframes` (in time order); mode "step" (default) or "ramp".
---@param keyframes table[]
---@param mode? TimelineMode
---@return Timeline
function timeline.new(keyframes, mode)
  assert(#keyframes > 0, "timeline needs at least one keyframe")
  for i = 2, #keyframes do
    assert(keyframes[i].t_s >= keyframes[i - 1].t_s, "timeline keyframes must be in time order")
  end
  return setmetatable({ frames = keyframes, mode = mode or "step" }, timeline)
end

-- Index of the latest keyframe at or before t (1 if t is before the first).
---@param t_s number
---@return integer
function timeline:index_at(t_s)
  local frames, i = self.frames, 1
  while i < #frames and frames[i + 1].t_s <= t_s do i = i + 1 end
  return i
end

-- The value of `name` at t_s: held (step) or interpolated (ramp).
---@param name string
---@param t_s number
---@return any
function timeline:value_at(name, t_s)
  local frames = self.frames
  local i = self:index_at(t_s)
  local a = frames[i][name]
  if self.mode ~= "ramp" or i == #frames or t_s <= frames[i].t_s then return a end
  local b = frames[i + 1][name]
  if b == nil then return a end
  local u = (t_s - frames[i].t_s) / (frames[i + 1].t_s - frames[i].t_s)
  return a + (b - a) * u
end

return timeline
