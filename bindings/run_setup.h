// What a run is made of, loaded as `scoutsim run SCENARIO --set NAME=VALUE ...` loads
// it: the scenario with its settings changed, the model with its `model.*` settings
// changed (engine/model_override.h), and the controller. The command line and the
// Python module share these steps, so a `--set` means the same in both.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "engine/controller.h"
#include "engine/model.h"
#include "engine/scenario.h"

namespace scout {

struct RunSetup {
  Scenario scenario;
  Model model;
  std::unique_ptr<Controller> controller;
};

// The scenario file with the settings among `sets` that do not start with "model."
// applied in order. Throws what load_scenario throws for the file, UsageError for a
// malformed or unknown setting (the message lists what can be set).
Scenario load_scenario_with_sets(const std::string& path, const std::vector<std::string>& sets);

// The scenario's model with the "model.*" settings among `sets` applied. Throws
// ModelError for the file, UsageError for a setting.
Model load_model_with_sets(const Scenario& scenario, const std::vector<std::string>& sets);

// The scenario's controller, its script loaded (ScriptError names file:line).
std::unique_ptr<Controller> make_scenario_controller(const Scenario& scenario);

// All three, in that order.
RunSetup load_run(const std::string& path, const std::vector<std::string>& sets);

}  // namespace scout
