-- Test data: an event that sets a setting no event can change (the run's length).
return {
  model = "models/scout2_planar.lua",
  controller = "scripts/bound_open_loop.lua",
  params = { stance_torque_back_nm = -40 },
  events = {
    { t_s = 2.0, set = { ["native.motor_model"] = false, friction = 0.6 } },
    { t_s = 4.0, set = { duration_s = 5 } },
  },
}
