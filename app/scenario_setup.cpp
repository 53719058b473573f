#include "app/scenario_setup.h"

#include <cstring>

#include "bindings/lua_controller.h"
#include "bindings/model_loader.h"
#include "bindings/scenario_loader.h"
#include "engine/model_override.h"

namespace scout {

void apply_scenario_sets(Scenario& sc, const std::vector<std::string>& sets) {
  for (const std::string& s : sets) {
    const size_t eq = s.find('=');
    if (eq == std::string::npos || eq == 0)
      throw UsageError("--set needs NAME=VALUE (got '" + s + "')");
    std::string error;
    if (!set_scenario_value(sc, s.substr(0, eq), parse_value(s.substr(eq + 1)), error)) {
      std::string known;
      for (const std::string& n : settable_names(sc)) known += (known.empty() ? "" : ", ") + n;
      throw UsageError("--set " + s + ": " + error + " (settable: " + known +
                       ", and model.<field> for any model field, docs/model_reference.md)");
    }
  }
}

void apply_model_sets(Model& model, const std::vector<std::string>& sets) {
  for (const std::string& set : sets) {
    const size_t eq = set.find('=');
    if (eq == std::string::npos) throw UsageError("--set needs NAME=VALUE (got '" + set + "')");
    try {
      const size_t from = std::strlen(kModelPrefix);
      set_model_value(model, set.substr(from, eq - from), parse_value(set.substr(eq + 1)));
    } catch (const ModelError& e) {
      throw UsageError(std::string("--set ") + e.what());
    }
  }
}

void split_sets(const std::vector<std::string>& sets, std::vector<std::string>& scenario_sets,
                std::vector<std::string>& model_sets) {
  for (const std::string& set : sets)
    (set.rfind(kModelPrefix, 0) == 0 ? model_sets : scenario_sets).push_back(set);
}

Loaded load_setup(const std::string& command, const std::string& scenario_path,
                  const std::vector<std::string>& sets, bool with_controller) {
  if (scenario_path.empty()) throw UsageError(command + " needs a SCENARIO file");
  Loaded l;
  l.scenario = load_scenario(scenario_path);
  std::vector<std::string> scenario_sets, model_sets;
  split_sets(sets, scenario_sets, model_sets);
  apply_scenario_sets(l.scenario, scenario_sets);
  l.model = load_model(l.scenario.model_path, l.scenario.model_path);
  apply_model_sets(l.model, model_sets);
  if (with_controller)
    l.controller = make_lua_controller(l.scenario.controller_path, l.scenario.params,
                                       static_cast<long long>(l.scenario.seed));
  return l;
}

}  // namespace scout
