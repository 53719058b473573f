#include "bindings/model_loader.h"

#include <algorithm>
#include <cmath>

#include "bindings/lua_state.h"
#include "bindings/lua_table.h"
#include "engine/error.h"

namespace scout {

namespace {

constexpr double kRad = M_PI / 180.0;

SegmentModel read_segment(lua::Table t) {
  SegmentModel s;
  s.mass_kg = t.number("mass_kg");
  s.inertia_kgm2 = t.number("inertia_kgm2");
  s.com_from_hip_m = t.number("com_from_hip_m");
  t.reject_unknown();
  return s;
}

SpringModel read_spring(lua::Table t) {
  SpringModel s;
  s.stiffness_npm = t.number("stiffness_npm");
  s.damping_nspm = t.number("damping_nspm");
  s.pretension_n = t.number_or("pretension_n", 0.0);
  s.rest_length_m = t.number("rest_length_m");
  s.travel_m = t.number("travel_m");
  s.stop_bounce = t.number_or("stop_bounce", 0.0);
  s.friction_n = t.number_or("friction_n", 0.0);
  s.stop_stiffness_npm = t.number_or("stop_stiffness_npm", s.stop_stiffness_npm);
  t.reject_unknown();
  return s;
}

ToeModel read_toe(lua::Table t) {
  ToeModel toe;
  toe.radius_m = t.number("radius_m");
  toe.friction = t.number("friction");
  toe.elasticity = t.number("elasticity");
  t.reject_unknown();
  return toe;
}

MotorModel read_motor(lua::Table t) {
  MotorModel m;
  m.supply_v = t.number("supply_v");
  m.torque_constant_nmpa = t.number("torque_constant_nmpa");
  m.terminal_resistance_ohm = t.number("terminal_resistance_ohm");
  m.gear_ratio = t.number("gear_ratio");
  m.belt_ratio = t.number("belt_ratio");
  m.gear_efficiency = t.number("gear_efficiency");
  m.belt_efficiency = t.number("belt_efficiency");
  m.current_limit_a = t.number("current_limit_a");
  m.count = t.integer_or("count", 1);
  t.reject_unknown();
  return m;
}

LegSensorModel read_sensor(lua::Table t) {
  LegSensorModel s;
  s.stance_on_m = t.number("stance_on_m");
  s.stance_off_m = t.number("stance_off_m");
  s.unloading_rate_mps = t.number("unloading_rate_mps");
  t.reject_unknown();
  return s;
}

LegModel read_leg(lua::Table t) {
  LegModel leg;
  leg.name = t.text("name");
  lua::Table hip = t.table("hip");
  leg.hip_m = {hip.number("forward_m"), hip.number_or("up_m", 0.0), -hip.number_or("left_m", 0.0)};
  hip.reject_unknown();
  leg.upper = read_segment(t.table("upper"));
  leg.lower = read_segment(t.table("lower"));
  leg.spring = read_spring(t.table("spring"));
  leg.toe = read_toe(t.table("toe"));
  leg.motor = read_motor(t.table("motor"));
  leg.sensor = read_sensor(t.table("sensor"));
  leg.hip_limit_rad = t.number_or("hip_limit_deg", 0.0) * kRad;
  t.reject_unknown();
  return leg;
}

// `pairs = { front = {"front_left", "front_right"}, ... }`: two legs a controller may
// read and command as one. Ordered by their first leg, so robot.legs[1] is stable.
std::vector<LegPair> read_pairs(lua::Table t, const Model& m) {
  std::vector<LegPair> pairs;
  std::vector<bool> used(m.legs.size(), false);
  lua_State* L = t.L();
  for (const std::string& name : t.keys()) {
    if (m.leg_index(name) >= 0) t.fail(name, "is a leg's name; a pair needs a name of its own");
    t.push(name);
    if (!lua_istable(L, -1) || lua_rawlen(L, -1) != 2)
      t.fail(name, "must list the pair's two legs, e.g. {\"front_left\", \"front_right\"}");
    LegPair pair;
    pair.name = name;
    for (int k = 0; k < 2; ++k) {
      lua_rawgeti(L, -1, k + 1);
      const std::string leg = lua_type(L, -1) == LUA_TSTRING ? lua_tostring(L, -1) : "";
      lua_pop(L, 1);
      const int i = m.leg_index(leg);
      if (i < 0) t.fail(name, "names no leg '" + leg + "'");
      if (used[i]) t.fail(name, "uses leg '" + leg + "', which is already in a pair");
      used[i] = true;
      pair.legs[k] = i;
    }
    lua_pop(L, 1);
    pairs.push_back(pair);
  }
  std::sort(pairs.begin(), pairs.end(), [](const LegPair& a, const LegPair& b) {
    return std::min(a.legs[0], a.legs[1]) < std::min(b.legs[0], b.legs[1]);
  });
  return pairs;
}

SensorModel read_sensors(lua::Table t) {
  SensorModel s;
  struct Field {
    const char* name;
    double* value;
  };
  const Field fields[] = {
      {"encoder_resolution_deg", &s.encoder_resolution_deg},
      {"backlash_deg", &s.backlash_deg},
      {"transmission_stiffness_nm_per_rad", &s.transmission_stiffness_nm_per_rad},
      {"transmission_damping_nms_per_rad", &s.transmission_damping_nms_per_rad},
      {"rotor_inertia_kgm2", &s.rotor_inertia_kgm2},
      {"leg_pot_range_m", &s.leg_pot_range_m},
      {"leg_pot_noise_m", &s.leg_pot_noise_m},
      {"laser_range_m", &s.laser_range_m},
      {"laser_noise_m", &s.laser_noise_m},
      {"laser_offset_m", &s.laser_offset_m},
      {"gyro_noise_radps", &s.gyro_noise_radps},
      {"gyro_bias_radps", &s.gyro_bias_radps},
      {"velocity_filter_hz", &s.velocity_filter_hz},
      {"torque_efficiency", &s.torque_efficiency},
  };
  for (const Field& f : fields) *f.value = t.number_or(f.name, *f.value);
  t.reject_unknown();
  return s;
}

}  // namespace

Model load_model(const std::string& path, const std::string& display) {
  lua::State lua(64u << 20);
  lua.open_safe_libs();
  lua.enable_base();
  lua.run_file<ModelError>(path, display, 1);
  lua::Table root(lua.L(), -1, display, "");
  Model m;
  m.source = display;
  m.name = root.text("name");
  m.planar = root.flag_or("planar", false);
  m.gravity_mps2 = root.number_or("gravity_mps2", 9.81);
  {
    lua::Table body = root.table("body");
    m.body.mass_kg = body.number("mass_kg");
    lua::Table inertia = body.table("inertia_kgm2");
    m.body.inertia_kgm2 = {inertia.number("roll"), inertia.number("yaw"), inertia.number("pitch")};
    inertia.reject_unknown();
    m.body.size_m = {body.number("length_m"), body.number("height_m"), body.number("width_m")};
    body.reject_unknown();
  }
  {
    lua::Table contact = root.table("contact");
    m.contact.stiffness_npm = contact.number("stiffness_npm");
    m.contact.body_friction = contact.number_or("body_friction", 0.6);
    contact.reject_unknown();
  }
  lua::Table legs = root.table("legs");
  for (int i = 1; i <= legs.length(); ++i) m.legs.push_back(read_leg(legs.element(i)));
  if (root.has("pairs")) m.pairs = read_pairs(root.table("pairs"), m);
  if (root.has("sensors")) m.sensors = read_sensors(root.table("sensors"));
  root.push("notes");  // free text for the reader of the file
  lua_pop(lua.L(), 1);
  root.reject_unknown();
  validate(m);
  return m;
}

}  // namespace scout
