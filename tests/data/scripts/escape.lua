-- Tries what a controller must not be able to do; each attempt is chosen by p.what.
local C = {}
function C.control(robot, cmd, p)
  if p.what == "io" then return io.open("/tmp/x", "w") end
  if p.what == "os" then return os.execute("true") end
  if p.what == "load" then return load("return 1") end
  if p.what == "require" then return require("os") end
  if p.what == "write_robot" then robot.pitch_rad = 3 end
  if p.what == "new_field" then robot.legs.front.foo = 1 end
  if p.what == "cmd_field" then cmd.front.torqe_nm = 1 end
  if p.what == "cmd_leg" then cmd.front = 5 end
  if p.what == "torque_word" then cmd.front.torque_nm = "big" end
  if p.what == "loop" then while true do end end
  if p.what == "pcall_loop" then
    while true do pcall(function() while true do end end) end
  end
  if p.what == "backtrack" then string.find(("a"):rep(30), ("a*"):rep(30) .. "b") end
  if p.what == "fine_patterns" then
    assert(("front_left"):find("front") == 1)
    assert(string.match("leg 12", "%d+") == "12")
    assert(select(2, string.gsub("a,b,c", ",", ";")) == 2)
    assert(("x"):rep(100000):find("x*y*", 1, true) == nil)  -- plain: no pattern at all
  end
  if p.what == "gc" then setmetatable({}, { __gc = function() while true do end end }) end
  if p.what == "leg_metatable" then setmetatable(robot.legs.front, {}) end
  if p.what == "cmd_metatable" then setmetatable(cmd.front, {}) end
  if p.what == "string_metatable" then getmetatable("").__index = {} end
  if p.what == "view_metatable" then assert(getmetatable(robot.legs.front) == "read-only", "visible") end
  if p.what == "backtrack_one" then string.find(("a"):rep(100000), "a*b") end
  if p.what == "plain_long" then string.find(("a"):rep(1000000), ("a"):rep(1000) .. "b", 1, true) end
  if p.what == "big_sort" then
    local t = {}
    for i = 1, 300000 do t[i] = i end
    table.sort(t)
  end
  if p.what == "long_move" then table.move({}, 1, 1e12, 2) end
  if p.what == "fine_tables" then
    local t = { 3, 1, 2 }
    table.sort(t)
    assert(t[1] == 1 and t[3] == 3)
    assert(#table.move({ 1, 2, 3 }, 1, 3, 2) == 4)
  end
end
return C
