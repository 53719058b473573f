// A controller written in Lua. The script returns a table with
//   control(robot, cmd, params)   called every control tick (required)
//   init(robot, params)           called once before the first tick (optional)
//   on_param(name, value)         called when an event changes a parameter (optional)
// `robot` is a read-only view of the State; `cmd.<leg>.torque_nm` is what it writes;
// `cmd.log.<name> = value` logs a channel. See docs/controllers.md.
#pragma once

#include <map>
#include <memory>
#include <string>

#include "engine/controller.h"
#include "engine/param.h"

namespace scout {

// Loads the script now (syntax errors throw ScriptError naming file:line). The
// script's math.random is seeded with random_seed before it is loaded.
std::unique_ptr<Controller> make_lua_controller(const std::string& path,
                                                const std::map<std::string, ParamValue>& params,
                                                long long random_seed = 1);

}  // namespace scout
