// What a run is made of, loaded as `scoutsim run SCENARIO --set NAME=VALUE ...` loads
// it: the scenario with its settings changed, the model with its `model.*` settings
// changed (engine/model_override.h), and the controller. The command line (run, bench,
// sweep, tune...) and the Python module share these steps, so a `--set` means the
// same in all of them. A bad setting is a UsageError (engine/error.h) whose message
// names the --set and lists what can be set.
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
  std::unique_ptr<Controller> controller;  // null when loaded without it
};

// Splits `sets` into the model.* ones and the others, each in its order.
void split_sets(const std::vector<std::string>& sets, std::vector<std::string>& scenario_sets,
                std::vector<std::string>& model_sets);

// Applies the settings among `sets` that do not start with "model." to `scenario`, in
// order; ignores the model.* ones.
void apply_scenario_sets(Scenario& scenario, const std::vector<std::string>& sets);

// Applies the "model.*" settings among `sets` to `model`, in order; ignores the others.
void apply_model_sets(Model& model, const std::vector<std::string>& sets);

// The scenario file with its non-model settings applied. Throws what load_scenario
// throws for the file, UsageError for a malformed or unknown setting.
Scenario load_scenario_with_sets(const std::string& path, const std::vector<std::string>& sets);

// The scenario's model with the "model.*" settings among `sets` applied. Throws
// ModelError for the file, UsageError for a setting.
Model load_model_with_sets(const Scenario& scenario, const std::vector<std::string>& sets);

// The scenario's controller, its script loaded (ScriptError names file:line).
std::unique_ptr<Controller> make_scenario_controller(const Scenario& scenario);

// All three, in that order (the controller only when `with_controller`).
RunSetup load_run(const std::string& path, const std::vector<std::string>& sets,
                  bool with_controller = true);

}  // namespace scout
