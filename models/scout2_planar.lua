-- Scout II held in the sagittal plane, as the thesis built it in Working Model 2D
-- (§2.4.2, Table 2.3). Data only: the engine reads the table this file returns.
--
-- Lumping. Working Model 2D had one front and one back leg, each standing for a
-- pair ("the front legs were considered as one leg", §2.4.2). Table 2.3 lists that
-- planar model's parameters, and we take them as the thesis did: a planar leg has
-- the table's mass (0.82 kg), inertia (0.019 kg m^2), stiffness (3600 N/m) and
-- damping (30 N s/m). The hip of a planar leg is driven by the pair's two motors, so
-- its torque-speed region is two motors' (count = 2: twice the torque at a given
-- speed, 75.6 N m at the current limit); the C1 stance torques (-10 / -40 N m) are
-- the pair's, which the real robot split as about 20 N m per back leg (§3.3.1).
-- models/scout2.lua splits each planar leg into two legs of half these values.
--
-- Calibrated. The thesis gives neither the spring pretension nor the motor's
-- terminal resistance. Both were chosen by running the C1 open-loop bound
-- (examples/bound_open_loop.lua) over a grid and keeping the values whose steady
-- gait matches Fig. 2-17 from several starts (docs/model.md has the grid).
-- With the stance thresholds below, no C1 bound exists without a pretension of this
-- order: what matters is the leg load at which a stance is sensed (docs/model.md).
-- Chosen with a flight servo that landed the legs 2.5 deg off; with the mended one C1
-- runs at 0.98 m/s, and a joint search found no better set (docs/results.md).
--
-- Assumptions not in the thesis are marked ASSUMED.

local function leg(name, forward_m)
  return {
    name = name,
    hip = { forward_m = forward_m, up_m = 0.0 },
    -- Table 2.3 gives 0.82 kg and 0.019 kg m^2 for the whole leg. ASSUMED split:
    -- the upper leg (hip shaft, tube, pulley) carries most of it.
    upper = { mass_kg = 0.60, inertia_kgm2 = 0.013, com_from_hip_m = 0.10 },
    lower = { mass_kg = 0.22, inertia_kgm2 = 0.003, com_from_hip_m = 0.22 },
    spring = {
      stiffness_npm = 3600,     -- Table 2.3
      damping_nspm = 30,        -- Table 2.3
      pretension_n = 175,       -- CALIBRATED (see the header)
      rest_length_m = 0.323,   -- Table 2.3, hip to the toe's far end at full extension
      travel_m = 0.10,         -- the 10 cm leg potentiometer range (§3.2)
      stop_bounce = 0.0,       -- the stop is a stiff rope in the thesis: no rebound
    },
    toe = {
      radius_m = 0.02,         -- ASSUMED rubber disk radius
      friction = 0.45,         -- measured in the lab (§2.4.2)
      elasticity = 0.8,        -- Table 2.3, coefficient of restitution
    },
    motor = {                  -- Table 2.4: Maxon 118777, gearhead 110404, belt
      supply_v = 24,
      torque_constant_nmpa = 0.0389,
      terminal_resistance_ohm = 0.7,  -- CALIBRATED (see the header)
      gear_ratio = 72.38,
      belt_ratio = 48 / 28,
      gear_efficiency = 0.68,
      belt_efficiency = 0.96,
      current_limit_a = 12,
      count = 2,               -- a planar leg is a pair of legs
    },
    sensor = {
      stance_on_m = 0.003,     -- ASSUMED potentiometer thresholds with hysteresis
      stance_off_m = 0.001,
      unloading_rate_mps = 0.02,
    },
  }
end

return {
  name = "scout2_planar",
  planar = true,
  gravity_mps2 = 9.81,
  body = {
    mass_kg = 23,                                        -- Table 2.3
    inertia_kgm2 = { pitch = 1.091, roll = 0.42, yaw = 1.3 },  -- pitch: Table 2.3
    length_m = 0.6,                                      -- 2L, hip to hip
    height_m = 0.126,                                    -- Table 2.3
    width_m = 0.45,
  },
  contact = {
    stiffness_npm = 2.0e5,     -- ground stiffness; keeps toe penetration under 3 mm
    body_friction = 0.6,
  },
  legs = {
    leg("front", 0.3),
    leg("back", -0.3),
  },
  notes = "Sagittal-plane Scout II; a leg stands for a pair (see the header).",
}
