// What every command that runs a scenario does first: load the scenario, apply the
// command line's --set values (scenario settings and model.<field>), load the model
// and the controller. The errors of a bad --set are UsageErrors (exit 2).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "engine/controller.h"
#include "engine/error.h"
#include "engine/model.h"
#include "engine/scenario.h"

namespace scout {

// Bad command-line usage: cli_main prints it with a pointer to --help and exits 2.
struct UsageError : Error {
  using Error::Error;
};

struct Loaded {
  Scenario scenario;
  Model model;
  std::unique_ptr<Controller> controller;
};

// Applies `sets` ("NAME=VALUE", no model.* ones) to `scenario`. Throws UsageError
// naming the --set and listing what is settable.
void apply_scenario_sets(Scenario& scenario, const std::vector<std::string>& sets);

// Applies `sets` ("model.PATH=VALUE") to `model`. Throws UsageError naming the --set.
void apply_model_sets(Model& model, const std::vector<std::string>& sets);

// Splits `sets` into the model.* ones and the others, in their order.
void split_sets(const std::vector<std::string>& sets, std::vector<std::string>& scenario_sets,
                std::vector<std::string>& model_sets);

// Loads `scenario_path` with `sets` applied; `command` names the command in the error
// for a missing SCENARIO. With `with_controller` false the controller is not loaded.
Loaded load_setup(const std::string& command, const std::string& scenario_path,
                  const std::vector<std::string>& sets, bool with_controller = true);

}  // namespace scout
