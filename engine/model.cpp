#include "engine/model.h"

#include <cmath>
#include <sstream>

#include "engine/error.h"
#include "engine/names.h"

namespace scout {

int Model::leg_index(const std::string& leg_name) const {
  for (size_t i = 0; i < legs.size(); ++i)
    if (legs[i].name == leg_name) return static_cast<int>(i);
  return -1;
}

double Model::total_mass_kg() const {
  double m = body.mass_kg;
  for (const auto& leg : legs) m += leg.upper.mass_kg + leg.lower.mass_kg;
  return m;
}

// ---- validation -------------------------------------------------------------------

namespace {

struct Checker {
  const Model& model;

  [[noreturn]] void fail(const std::string& field, const std::string& what, double got) const {
    std::ostringstream os;
    os << model.source << ": field '" << field << "' " << what << " (got " << got << ")";
    throw ModelError(os.str());
  }
  void positive(const std::string& field, double v) const {
    if (!(v > 0) || !std::isfinite(v)) fail(field, "must be a positive number", v);
  }
  void non_negative(const std::string& field, double v) const {
    if (!(v >= 0) || !std::isfinite(v)) fail(field, "must be zero or positive", v);
  }
  void fraction(const std::string& field, double v) const {
    if (!(v >= 0 && v <= 1)) fail(field, "must lie between 0 and 1", v);
  }
};

void check_leg(const Checker& c, const LegModel& leg, const std::string& p) {
  c.positive(p + ".upper.mass_kg", leg.upper.mass_kg);
  c.positive(p + ".upper.inertia_kgm2", leg.upper.inertia_kgm2);
  c.non_negative(p + ".upper.com_from_hip_m", leg.upper.com_from_hip_m);
  c.positive(p + ".lower.mass_kg", leg.lower.mass_kg);
  c.positive(p + ".lower.inertia_kgm2", leg.lower.inertia_kgm2);
  c.non_negative(p + ".lower.com_from_hip_m", leg.lower.com_from_hip_m);
  const SpringModel& s = leg.spring;
  c.positive(p + ".spring.stiffness_npm", s.stiffness_npm);
  c.non_negative(p + ".spring.damping_nspm", s.damping_nspm);
  c.non_negative(p + ".spring.pretension_n", s.pretension_n);
  c.positive(p + ".spring.rest_length_m", s.rest_length_m);
  c.positive(p + ".spring.travel_m", s.travel_m);
  if (s.travel_m >= s.rest_length_m)
    c.fail(p + ".spring.travel_m", "must be shorter than rest_length_m", s.travel_m);
  c.fraction(p + ".spring.stop_bounce", s.stop_bounce);
  c.non_negative(p + ".spring.friction_n", s.friction_n);
  c.positive(p + ".spring.stop_stiffness_npm", s.stop_stiffness_npm);
  c.positive(p + ".toe.radius_m", leg.toe.radius_m);
  c.non_negative(p + ".toe.friction", leg.toe.friction);
  c.fraction(p + ".toe.elasticity", leg.toe.elasticity);
  const MotorModel& m = leg.motor;
  c.positive(p + ".motor.supply_v", m.supply_v);
  c.positive(p + ".motor.torque_constant_nmpa", m.torque_constant_nmpa);
  c.positive(p + ".motor.terminal_resistance_ohm", m.terminal_resistance_ohm);
  c.positive(p + ".motor.gear_ratio", m.gear_ratio);
  c.positive(p + ".motor.belt_ratio", m.belt_ratio);
  c.positive(p + ".motor.gear_efficiency", m.gear_efficiency);
  c.fraction(p + ".motor.gear_efficiency", m.gear_efficiency);
  c.positive(p + ".motor.belt_efficiency", m.belt_efficiency);
  c.fraction(p + ".motor.belt_efficiency", m.belt_efficiency);
  c.positive(p + ".motor.current_limit_a", m.current_limit_a);
  if (m.count < 1) c.fail(p + ".motor.count", "must be at least 1", m.count);
  c.positive(p + ".sensor.stance_on_m", leg.sensor.stance_on_m);
  c.non_negative(p + ".sensor.stance_off_m", leg.sensor.stance_off_m);
  if (leg.sensor.stance_off_m >= leg.sensor.stance_on_m)
    c.fail(p + ".sensor.stance_off_m", "must be below stance_on_m (hysteresis)",
           leg.sensor.stance_off_m);
  c.non_negative(p + ".sensor.unloading_rate_mps", leg.sensor.unloading_rate_mps);
  c.non_negative(p + ".hip_limit_deg", leg.hip_limit_rad * 180 / M_PI);  // as the file says it
}

}  // namespace

void validate(const Model& model) {
  Checker c{model};
  c.positive("gravity_mps2", model.gravity_mps2);
  c.positive("body.mass_kg", model.body.mass_kg);
  // Named as the model file names them (the loader's order: roll, yaw, pitch; x, y, z).
  const char* inertia[] = {"roll", "yaw", "pitch"};
  const char* size[] = {"length_m", "height_m", "width_m"};
  for (int i = 0; i < 3; ++i) {
    c.positive(std::string("body.inertia_kgm2.") + inertia[i], model.body.inertia_kgm2[i]);
    c.positive(std::string("body.") + size[i], model.body.size_m[i]);
  }
  c.positive("contact.stiffness_npm", model.contact.stiffness_npm);
  c.non_negative("contact.body_friction", model.contact.body_friction);
  const SensorModel& s = model.sensors;
  c.non_negative("sensors.encoder_resolution_deg", s.encoder_resolution_deg);
  c.non_negative("sensors.backlash_deg", s.backlash_deg);
  c.positive("sensors.transmission_stiffness_nm_per_rad", s.transmission_stiffness_nm_per_rad);
  c.non_negative("sensors.transmission_damping_nms_per_rad", s.transmission_damping_nms_per_rad);
  c.positive("sensors.rotor_inertia_kgm2", s.rotor_inertia_kgm2);
  c.positive("sensors.leg_pot_range_m", s.leg_pot_range_m);
  c.non_negative("sensors.leg_pot_noise_m", s.leg_pot_noise_m);
  c.positive("sensors.laser_range_m", s.laser_range_m);
  c.non_negative("sensors.laser_noise_m", s.laser_noise_m);
  c.positive("sensors.laser_offset_m", s.laser_offset_m);
  c.non_negative("sensors.gyro_noise_radps", s.gyro_noise_radps);
  c.positive("sensors.velocity_filter_hz", s.velocity_filter_hz);
  c.positive("sensors.torque_efficiency", s.torque_efficiency);
  for (const LegPair& pair : model.pairs)
    if (!is_column_name(pair.name))
      throw ModelError(model.source + ": field 'pairs." + pair.name +
                       "': a pair name becomes log columns: " + kColumnNameRule);
  if (model.legs.empty()) {
    throw ModelError(model.source + ": field 'legs' must list at least one leg");
  }
  for (size_t i = 0; i < model.legs.size(); ++i) {
    const std::string p = "legs[" + std::to_string(i + 1) + "]";
    check_leg(c, model.legs[i], p);
    if (!is_column_name(model.legs[i].name))
      throw ModelError(model.source + ": field '" + p + ".name' = '" + model.legs[i].name +
                       "': a leg name becomes log columns: " + kColumnNameRule);
    for (size_t j = 0; j < i; ++j)
      if (model.legs[j].name == model.legs[i].name)
        throw ModelError(model.source + ": field '" + p + ".name' repeats leg name '" +
                         model.legs[i].name + "'");
  }
}

}  // namespace scout
