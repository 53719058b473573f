// The LuaLS declarations (scripts/types/scoutsim.lua) against the views the engine
// really hands a controller: every field a script can read from `robot`, a leg, a
// pair and a leg command is declared, and nothing declared is missing. Read by a real
// controller on the real 3D model (which has pairs).
#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <sstream>
#include <string>

#include "bindings/model_loader.h"
#include "tests/test_util.h"

namespace scout {
namespace {

using Names = std::set<std::string>;

// The `---@field` names of `---@class <name>` (and of the class it extends).
Names declared_fields(const std::string& text, const std::string& name) {
  Names out;
  std::istringstream in(text);
  std::string line, parent;
  bool inside = false;
  while (std::getline(in, line)) {
    if (line.rfind("---@class ", 0) == 0) {
      std::string decl = line.substr(10);
      const size_t colon = decl.find(':');
      const std::string cls = decl.substr(0, std::min(colon, decl.find(' ')));
      inside = cls == name;
      if (inside && colon != std::string::npos) parent = decl.substr(colon + 2);
      continue;
    }
    if (!inside) continue;
    if (line.rfind("---@field ", 0) != 0) {
      inside = false;
      continue;
    }
    std::string field = line.substr(10, line.find(' ', 10) - 10);
    if (!field.empty() && field.back() == '?') field.pop_back();
    if (field[0] != '[') out.insert(field);
  }
  if (!parent.empty())
    for (const std::string& f : declared_fields(text, parent)) out.insert(f);
  return out;
}

// "a,b,c" as a set.
Names split(const std::string& list) {
  Names out;
  std::istringstream in(list);
  std::string item;
  while (std::getline(in, item, ',')) out.insert(item);
  return out;
}

// What one view holds, from the message of a script that lists its keys and stops.
std::string listed(const std::string& error, const std::string& view) {
  const size_t at = error.find(view + "=");
  EXPECT_NE(at, std::string::npos) << error;
  if (at == std::string::npos) return "";
  const size_t from = at + view.size() + 1;
  return error.substr(from, error.find(';', from) - from);
}

TEST(LuaTypes, DeclarationsMatchTheViewsAControllerGets) {
  const std::string dir = test::temp_dir("lua_types");
  std::filesystem::create_directories(dir);
  const std::string script = dir + "/list_keys.lua";
  test::write_file(script, R"(
local function keys(t)
  local k = {}
  for name in pairs(t) do if type(name) == "string" then k[#k + 1] = name end end
  table.sort(k)
  return table.concat(k, ",")
end
return { control = function(robot, cmd)
  error("robot=" .. keys(robot) .. ";leg=" .. keys(robot.each[1]) .. ";pair=" ..
        keys(robot.legs[1]) .. ";command=" .. keys(cmd.front_left) .. ";")
end }
)");
  const Model model = load_model(std::string(SCOUT_SOURCE_DIR) + "/models/scout2.lua", "scout2");
  const std::string error = test::script_error(model, SimConfig{}, script, {});
  const std::string types =
      test::read_file(std::string(SCOUT_SOURCE_DIR) + "/scripts/types/scoutsim.lua");
  EXPECT_EQ(split(listed(error, "robot")), declared_fields(types, "Robot"));
  EXPECT_EQ(split(listed(error, "leg")), declared_fields(types, "Leg"));
  EXPECT_EQ(split(listed(error, "pair")), declared_fields(types, "Pair"));
  const Names command = split(listed(error, "command"));
  for (const std::string& f : command)
    EXPECT_TRUE(declared_fields(types, "LegCommand").count(f)) << f;
  EXPECT_TRUE(declared_fields(types, "LegCommand").count("torque_nm"));
  EXPECT_TRUE(declared_fields(types, "Command").count("log"));
}

}  // namespace
}  // namespace scout
