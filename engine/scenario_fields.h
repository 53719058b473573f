// Every field of a scenario file, once. The settings (what `--set` and a timed event
// may change too) say where their value goes and what they accept: set_scenario_value
// and settable_names go through them. The other fields (the model, the start, the
// events...) are read by bindings/scenario_loader.cpp, which refuses a key this table
// does not list. `scoutsim reference scenario` prints both (docs/scenario_reference.md).
#pragma once

#include <limits>
#include <string>
#include <variant>
#include <vector>

#include "engine/scenario.h"

namespace scout {

// Where a setting's value goes: a number, a flag, or a slip detection method (a word).
using SettingSlot = std::variant<double*, bool*, SlipMethod*>;

struct Setting {
  const char* name;  // as a file (in its table), --set and an event write it
  const char* unit;  // "" when dimensionless
  SettingSlot (*at)(Scenario&);
  const char* what;  // the error: "'<name>' needs <what>"
  const char* doc;   // one line for the reference
  // Numbers: accepted from lo (excluded unless lo_included) to hi (included).
  double lo = -std::numeric_limits<double>::infinity();
  bool lo_included = false;
  double hi = std::numeric_limits<double>::infinity();
  bool whole = false;                  // a whole number
  bool degrees = false;                // given in degrees, stored in radians
  const char* type_what = nullptr;     // the error for a value that is not a number
  const char* default_note = nullptr;  // the default in words, when its value misleads
};

const std::vector<Setting>& scenario_settings();
const Setting* find_setting(const std::string& name);  // nullptr when none

// A field the scenario loader reads itself (not a setting).
struct FileField {
  const char* path;  // "initial.x_m", "events[i].t_s"
  const char* type;
  const char* unit;
  bool required;
  const char* fallback;  // the default, in words
  const char* bounds;
  const char* doc;
  const char* example;  // a valid Lua value, for the test that loads every field
};

const std::vector<FileField>& scenario_file_fields();

// True when the reference lists `key` in the scenario table at `section` ("" for the
// root, "initial", "final_posture", "events[i]").
bool documented_scenario_field(const std::string& section, const std::string& key);

std::string scenario_reference_markdown();

}  // namespace scout
