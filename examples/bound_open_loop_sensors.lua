-- The open-loop bound C1 of thesis Fig. 2-17 with realistic sensing (§3.2, Fig. 3-4).
-- The controller and the native functions read the sensor model of docs/sensors.md
-- (encoders behind a 3 deg backlash, noisy potentiometers, lasers and gyro). Thesis
-- Fig. 3-4: simulation and robot both reach about 1.2 m/s after about 3 s; this
-- controller needs no speed signal.
local s = base("bound_open_loop.lua")
s.description = "Open-loop bound C1 with the sensor model (Fig. 3-4)"
s.figure = "3-4"
s.native.sensor_model = true
s.native.sensor_seed = 1
return s
