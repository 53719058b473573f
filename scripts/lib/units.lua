-- Unit conversions used at the edges (the thesis gives angles in degrees).
local units = {}
units.deg = math.pi / 180        -- rad per degree
units.rad = 180 / math.pi        -- degrees per rad
---@param deg number
---@return number rad
function units.to_rad(deg) return deg * units.deg end
---@param rad number
---@return number deg
function units.to_deg(rad) return rad * units.rad end
return units
