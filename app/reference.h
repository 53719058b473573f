// `scoutsim reference model|scenario`: the file formats' references as Markdown,
// printed from the tables the loaders read with (docs/model_reference.md and
// docs/scenario_reference.md are this output).
#pragma once

#include <string>
#include <vector>

namespace scout {

extern const char* const kReferenceUsage;

// Returns the exit status: 0 printed, 2 bad usage.
int cmd_reference(const std::vector<std::string>& args);

}  // namespace scout
