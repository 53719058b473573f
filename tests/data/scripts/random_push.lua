-- The C1 bound with a random extra push in stance: math.random must give the same
-- numbers on every run of a scenario (its `seed`), and other numbers for another seed.
local bound = require("open_loop")
local C = {}

function C.control(robot, cmd, p)
  local r = math.random()
  for _, leg in ipairs(robot.legs) do
    local push = leg.name == "back" and -40 or -10
    cmd[leg.name].torque_nm = bound.torque(robot, leg, leg.name == "back" and 18 or 22,
                                           push + 10 * (r - 0.5), p)
  end
  cmd.log.random = r
end

return C
