-- Logs a channel whose name would break log.csv's header.
return {
  control = function(robot, cmd)
    cmd.log["speed, m/s"] = robot.vx_mps
  end,
}
