#include "engine/scenario.h"

#include <cmath>

#include "engine/scenario_fields.h"

namespace scout {

namespace {

bool need(bool ok, const std::string& name, const char* what, std::string& error) {
  if (!ok) error = "'" + name + "' needs " + what;
  return ok;
}

// Sets one setting of the table (engine/scenario_fields.h) from `v`, or says what it needs.
bool apply_setting(const Setting& st, Scenario& s, const ParamValue& v, std::string& error) {
  const SettingSlot slot = st.at(s);
  if (auto flag = std::get_if<bool*>(&slot)) {
    const bool* b = std::get_if<bool>(&v);
    if (!need(b != nullptr, st.name, st.what, error)) return false;
    **flag = *b;
    return true;
  }
  if (auto method = std::get_if<SlipMethod*>(&slot)) {
    const std::string* word = std::get_if<std::string>(&v);
    return need(word && parse_slip_method(*word, **method), st.name, st.what, error);
  }
  const double* d = std::get_if<double>(&v);
  const bool number = d && std::isfinite(*d);
  if (st.type_what && !need(number, st.name, st.type_what, error)) return false;
  const bool in_range = number && (st.lo_included ? *d >= st.lo : *d > st.lo) && *d <= st.hi &&
                        (!st.whole || *d == std::floor(*d));
  if (!need(in_range, st.name, st.what, error)) return false;
  *std::get<double*>(slot) = st.degrees ? *d * M_PI / 180.0 : *d;
  return true;
}

}  // namespace

bool set_native_value(NativeConfig& n, const std::string& name, const ParamValue& v,
                      std::string& error) {
  const Setting* st = name.rfind("native.", 0) == 0 ? find_setting(name) : nullptr;
  if (!st) {
    error = "unknown setting '" + name + "'";
    return false;
  }
  Scenario s;
  s.sim.native = n;
  if (!apply_setting(*st, s, v, error)) return false;
  n = s.sim.native;
  return true;
}

bool set_scenario_value(Scenario& s, const std::string& name, const ParamValue& v,
                        std::string& error) {
  if (const Setting* st = find_setting(name)) return apply_setting(*st, s, v, error);
  if (name.rfind("native.", 0) == 0 || name.rfind("failure.", 0) == 0 ||
      name.rfind("push.", 0) == 0) {
    error = "unknown setting '" + name + "'";
    return false;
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
  std::vector<std::string> names;
  for (const Setting& st : scenario_settings()) names.push_back(st.name);
  for (const auto& p : s.params) names.push_back(p.first);
  return names;
}

}  // namespace scout
