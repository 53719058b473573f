#include "app/reference.h"

#include <iostream>

#include "engine/model_fields.h"
#include "engine/scenario_fields.h"

namespace scout {

const char* const kReferenceUsage =
    "usage: scoutsim reference model|scenario\n"
    "\n"
    "Prints every field of a model or scenario file as a Markdown table: its type, unit,\n"
    "whether it is required, its default and its bounds. The loaders read with the same\n"
    "tables; docs/model_reference.md and docs/scenario_reference.md are this output.\n";

int cmd_reference(const std::vector<std::string>& args) {
  const std::string what = args.empty() ? "" : args[0];
  if (what == "--help" || what == "-h") {
    std::cout << kReferenceUsage;
    return 0;
  }
  if (args.size() != 1 || (what != "model" && what != "scenario")) {
    std::cerr << "scoutsim: reference needs 'model' or 'scenario'\n" << kReferenceUsage;
    return 2;
  }
  std::cout << (what == "model" ? model_reference_markdown() : scenario_reference_markdown());
  return 0;
}

}  // namespace scout
