// `scoutsim stability SCENARIO`: the gait's return map, its fixed point and eigenvalues
// (engine/stability.h, docs/stability.md).
#pragma once

#include <string>

#include "engine/model.h"
#include "engine/scenario.h"

namespace scout {

extern const char* const kStabilityUsage;

struct StabilityFlags {
  std::string section = "front-touchdown";  // --section
  std::string step_scale = "1";             // --step-scale, as given
  std::string settle = "10";                // --settle: tolerance in steps, as given
  std::string out_dir;                      // --out (default out/<scenario name>)
  bool quiet = false;
};

// Returns the exit status: 0 stable, 1 not stable or the analysis failed (a gait that
// never crosses the section, falls or does not settle), 2 bad usage.
int cmd_stability(const Scenario& scenario, const Model& model, const StabilityFlags& flags);

}  // namespace scout
