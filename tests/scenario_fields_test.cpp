// The scenario field tables (engine/scenario_fields.h) against the loader, --set and
// the docs: docs/scenario_reference.md is what the tables print; a scenario that
// gives every documented field loads, each setting landing where the table says; a
// key the tables do not list is refused; --set knows exactly the table's settings.
#include "engine/scenario_fields.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <string>

#include "bindings/scenario_loader.h"
#include "engine/error.h"
#include "tests/test_util.h"

namespace scout {
namespace {

// A value each setting accepts: its default when valid, else its lowest bound.
ParamValue sample(const Setting& st) {
  Scenario fresh;
  const SettingSlot slot = st.at(fresh);
  if (auto b = std::get_if<bool*>(&slot)) return !**b;
  if (std::holds_alternative<SlipMethod*>(slot)) return std::string("hip_rate");
  const double v = *std::get<double*>(slot);
  std::string error;
  if (set_scenario_value(fresh, st.name, v, error)) return st.whole ? v + 1 : v == 0 ? 0.25 : v / 2;
  return st.lo_included ? st.lo : st.lo + 0.5;
}

std::string lua_text(const ParamValue& v) {
  if (const std::string* s = std::get_if<std::string>(&v)) return "\"" + *s + "\"";
  return to_string(v);
}

std::string section_of(const std::string& path) {
  const size_t dot = path.find('.');
  return dot == std::string::npos ? "" : path.substr(0, dot);
}

std::string key_of(const std::string& path) {
  const size_t dot = path.find('.');
  return dot == std::string::npos ? path : path.substr(dot + 1);
}

// Every documented field with a value: the settings' samples and the file fields'
// examples, grouped into their tables.
std::string every_field_scenario() {
  std::map<std::string, std::string> tables;  // section -> "k = v, ..."
  std::string root;
  auto add = [&](const std::string& path, const std::string& value) {
    const std::string section = section_of(path);
    if (section.empty())
      root += "  " + path + " = " + value + ",\n";
    else
      tables[section] += key_of(path) + " = " + value + ", ";
  };
  for (const Setting& st : scenario_settings()) add(st.name, lua_text(sample(st)));
  for (const FileField& f : scenario_file_fields())
    if (f.example && std::string(f.path).find('[') == std::string::npos) add(f.path, f.example);
  for (const auto& [section, fields] : tables) root += "  " + section + " = { " + fields + "},\n";
  return "return {\n" + root +
         "  params = { hip_deg = 0, kp_nm_per_rad = 40, kd_nms_per_rad = 1 },\n}\n";
}

TEST(ScenarioFields, ReferenceDocIsWhatTheTablesPrint) {
  const std::string doc =
      test::read_file(std::string(SCOUT_SOURCE_DIR) + "/docs/scenario_reference.md");
  EXPECT_EQ(doc, scenario_reference_markdown())
      << "docs/scenario_reference.md differs from the loader's tables; regenerate it with\n"
         "  build/scoutsim reference scenario > docs/scenario_reference.md";
}

TEST(ScenarioFields, AScenarioWithEveryDocumentedFieldLoads) {
  const std::string dir = test::temp_dir("scenario_fields_all");
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/every_field.lua";
  const std::string text = every_field_scenario();
  test::write_file(path, text);
  Scenario s;
  try {
    s = load_scenario(path);
  } catch (const Error& e) {
    FAIL() << e.what() << "\n" << text;
  }
  for (const Setting& st : scenario_settings()) {
    Scenario expected;
    std::string error;
    ASSERT_TRUE(set_scenario_value(expected, st.name, sample(st), error)) << error;
    const SettingSlot got = st.at(s), want = st.at(expected);
    if (auto d = std::get_if<double*>(&got))
      EXPECT_EQ(**d, *std::get<double*>(want)) << st.name;
    else if (auto b = std::get_if<bool*>(&got))
      EXPECT_EQ(**b, *std::get<bool*>(want)) << st.name;
    else
      EXPECT_EQ(*std::get<SlipMethod*>(got), *std::get<SlipMethod*>(want)) << st.name;
  }
  EXPECT_EQ(s.figure, "2-17");
  EXPECT_EQ(s.description, "every field");
  EXPECT_TRUE(s.final_posture.declared);
  ASSERT_EQ(s.events.size(), 1u);
}

TEST(ScenarioFields, AKeyTheTablesDoNotListIsRefused) {
  const std::string dir = test::temp_dir("scenario_fields_unknown");
  std::filesystem::create_directories(dir);
  for (const char* table : {"", "initial", "final_posture", "native", "failure"}) {
    std::string text = every_field_scenario();
    const std::string section = table;
    if (section.empty())
      text.replace(text.find("{\n") + 2, 0, "  warp_factor = 9,\n");
    else
      text.replace(text.find("  " + section + " = { ") + section.size() + 6, 0,
                   "warp_factor = 9, ");
    const std::string path = dir + "/unknown.lua";
    test::write_file(path, text);
    std::string error;
    try {
      load_scenario(path);
    } catch (const Error& e) {
      error = e.what();
    }
    const std::string field = section.empty() ? "warp_factor" : section + ".warp_factor";
    EXPECT_NE(error.find("field '" + field + "'"), std::string::npos) << error << "\n" << text;
  }
}

TEST(ScenarioFields, SetKnowsExactlyTheSettings) {
  Scenario s;
  s.params["gain"] = 1.0;
  const std::vector<std::string> names = settable_names(s);
  ASSERT_EQ(names.size(), scenario_settings().size() + 1);
  for (size_t i = 0; i < scenario_settings().size(); ++i)
    EXPECT_EQ(names[i], scenario_settings()[i].name);
  EXPECT_EQ(names.back(), "gain");
  for (const Setting& st : scenario_settings()) {
    EXPECT_TRUE(documented_scenario_field(section_of(st.name), key_of(st.name))) << st.name;
    std::string error;
    EXPECT_FALSE(set_scenario_value(s, st.name, std::string("not a value"), error)) << st.name;
    EXPECT_NE(error.find(std::string("'") + st.name + "' needs"), std::string::npos) << error;
  }
}

}  // namespace
}  // namespace scout
