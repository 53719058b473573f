-- Tracks each leg's stance time: the controller uses the previous stance as the
-- expected duration of the next (thesis §2.5.2).
---@class StanceTimer
---@field default_s number s, expected stance before any was measured
local stance_timer = {}
stance_timer.__index = stance_timer

-- default_s: the expected stance before any stance has been measured.
---@param default_s number
---@return StanceTimer
function stance_timer.new(default_s)
  return setmetatable({ default_s = default_s, last = {} }, stance_timer)
end

-- The previous completed stance of this leg, s (the sensor's own measure).
---@param leg LegView a leg or a pair
---@return number stance_s
function stance_timer:expected_s(leg)
  if leg.last_stance_s and leg.last_stance_s > 0 then return leg.last_stance_s end
  return self.default_s
end

return stance_timer
