#include "engine/scenario.h"

#include <cmath>

namespace scout {

namespace {

bool as_number(const ParamValue& v, double& out) {
  if (const double* d = std::get_if<double>(&v)) {
    out = *d;
    return std::isfinite(out);
  }
  return false;
}

bool as_flag(const ParamValue& v, bool& out) {
  if (const bool* b = std::get_if<bool>(&v)) {
    out = *b;
    return true;
  }
  return false;
}

bool need(bool ok, const std::string& name, const char* what, std::string& error) {
  if (!ok) error = "'" + name + "' needs " + what;
  return ok;
}

// A numeric setting and its allowed range (lo, hi].
struct Number {
  const char* name;
  double* field;
  double lo, hi;
  const char* what = "a number in range";
};

bool set_number(const Number& num, const ParamValue& v, std::string& error) {
  double d = 0;
  if (!need(as_number(v, d) && d > num.lo && d <= num.hi, num.name, num.what, error)) return false;
  *num.field = d;
  return true;
}

// Applies a "failure.<name>" change (engine/gait_failure.h); false with a message.
bool set_failure_value(FailureConfig& f, const std::string& name, const ParamValue& v,
                       std::string& error) {
  if (name == "failure.detect") return need(as_flag(v, f.detect), name, "true or false", error);
  const Number numbers[] = {
      {"failure.stop_after_s", &f.stop_after_s, -1e300, 1e300,
       "a number of seconds (< 0: run to the end)"},
      {"failure.pitch_limit_deg", &f.pitch_limit_deg, -1e300, 180,
       "a number of degrees up to 180 (< 0: the model's own bound)"},
      {"failure.behind_deg", &f.behind_deg, -1e-12, 90, "a number of degrees from 0 to 90"},
      {"failure.stub_s", &f.stub_s, 0, 10, "a number of seconds above 0, at most 10"},
      {"failure.drag_s", &f.drag_s, 0, 10, "a number of seconds above 0, at most 10"},
  };
  for (const Number& num : numbers)
    if (name == num.name) return set_number(num, v, error);
  error = "unknown setting '" + name + "'";
  return false;
}

}  // namespace

bool set_native_value(NativeConfig& n, const std::string& name, const ParamValue& v,
                      std::string& error) {
  SlipDetectConfig& sd = n.slip_detect;
  if (name == "native.motor_model")
    return need(as_flag(v, n.motor_model), name, "true or false", error);
  if (name == "native.slip_prevention")
    return need(as_flag(v, n.slip_prevention), name, "true or false", error);
  if (name == "native.slip_recovery")
    return need(as_flag(v, sd.recovery), name, "true or false", error);
  if (name == "native.sensor_model")
    return need(as_flag(v, n.sensor_model), name, "true or false", error);
  if (name == "native.slip_detection") {
    const std::string* word = std::get_if<std::string>(&v);
    return need(word && parse_slip_method(*word, sd.method), name, "off, hip_rate or acceleration",
                error);
  }
  const Number numbers[] = {
      {"native.slip_safety", &n.slip_safety, 0, 1},
      {"native.slip_friction", &n.slip_friction, -1e-12, 1e9},
      {"native.hip_accel_threshold_radps2", &sd.hip_accel_threshold_radps2, 0, 1e9},
      {"native.accel_threshold_mps2", &sd.accel_threshold_mps2, 0, 1e9},
      {"native.dynamic_friction_ratio", &sd.dynamic_friction_ratio, 0, 1},
      {"native.sensor_seed", &n.sensor_seed, 0, 4e9},
  };
  for (const Number& num : numbers)
    if (name == num.name) return set_number(num, v, error);
  error = "unknown setting '" + name + "'";
  return false;
}

bool set_scenario_value(Scenario& s, const std::string& name, const ParamValue& v,
                        std::string& error) {
  double d = 0;
  if (name.rfind("native.", 0) == 0) return set_native_value(s.sim.native, name, v, error);
  if (name.rfind("failure.", 0) == 0) return set_failure_value(s.failure, name, v, error);
  if (name == "friction") {
    if (!need(as_number(v, d) && d >= 0, name, "a number >= 0", error)) return false;
    s.sim.ground_friction = d;
    return true;
  }
  if (name == "duration_s") {
    if (!need(as_number(v, d) && d > 0 && d <= kMaxDuration_s, name,
              "a number of seconds above 0, at most 1e6 (11.6 simulated days)", error))
      return false;
    s.duration_s = d;
    return true;
  }
  if (name == "physics_dt_s") {
    // Below 1e-5 s a run is a hang in all but name; above the control period the
    // controller would skip steps.
    if (!need(as_number(v, d) && d >= kMinPhysicsDt_s && d <= s.sim.control_dt_s, name,
              "a number of seconds from 1e-05 to the control period (0.001)", error))
      return false;
    s.sim.physics_dt_s = d;
    return true;
  }
  if (name == "initial.vx_mps" || name == "initial.height_m" || name == "initial.pitch_deg") {
    if (!need(as_number(v, d), name, "a number", error)) return false;
    if (!need(name != "initial.height_m" || valid_start_height(d), name,
              "a number > 0 and at most 100 (m)", error))
      return false;
    InitialPose& p = s.sim.initial;
    (name == "initial.vx_mps"     ? p.vx_mps
     : name == "initial.height_m" ? p.height_m
                                  : p.pitch_rad) =
        name == "initial.pitch_deg" ? d * M_PI / 180.0 : d;
    return true;
  }
  if (name == "seed") {
    if (!need(as_number(v, d) && d >= 0 && d <= 9e15 && d == std::floor(d), name,
              "a whole number from 0 to 9e15", error))
      return false;
    s.seed = d;
    return true;
  }
  if (name == "log_rate_hz") {
    if (!need(as_number(v, d) && d > 0, name, "a number > 0", error)) return false;
    s.log_rate_hz = d;
    return true;
  }
  std::string key = name.rfind("params.", 0) == 0 ? name.substr(7) : name;
  auto it = s.params.find(key);
  if (it == s.params.end()) {
    error = "unknown setting '" + name + "'";
    return false;
  }
  if (it->second.index() != v.index()) {
    const char* kinds[] = {"a number", "true or false", "a word"};
    error = "'" + name + "' needs " + kinds[it->second.index()] + " (got '" + to_string(v) + "')";
    return false;
  }
  it->second = v;
  return true;
}

std::vector<std::string> settable_names(const Scenario& s) {
  std::vector<std::string> names = {"duration_s",
                                    "physics_dt_s",
                                    "log_rate_hz",
                                    "seed",
                                    "friction",
                                    "native.motor_model",
                                    "native.slip_prevention",
                                    "native.slip_safety",
                                    "native.slip_friction",
                                    "native.slip_detection",
                                    "native.slip_recovery",
                                    "native.hip_accel_threshold_radps2",
                                    "native.accel_threshold_mps2",
                                    "native.dynamic_friction_ratio",
                                    "native.sensor_model",
                                    "native.sensor_seed",
                                    "initial.vx_mps",
                                    "initial.height_m",
                                    "initial.pitch_deg",
                                    "failure.detect",
                                    "failure.stop_after_s",
                                    "failure.pitch_limit_deg",
                                    "failure.behind_deg",
                                    "failure.stub_s",
                                    "failure.drag_s"};
  for (const auto& p : s.params) names.push_back(p.first);
  return names;
}

}  // namespace scout
