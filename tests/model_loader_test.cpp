#include "bindings/model_loader.h"

#include <gtest/gtest.h>

#include <string>

#include "engine/error.h"

namespace scout {
namespace {

// Loads a broken model under tests/data/models/ and returns the error it raises.
std::string load_error(const std::string& file) {
  const std::string display = "tests/data/models/" + file;
  try {
    load_model(std::string(SCOUT_TEST_DATA) + "/models/" + file, display);
  } catch (const ModelError& e) {
    return e.what();
  }
  ADD_FAILURE() << display << " loaded without an error";
  return "";
}

TEST(ModelLoader, PlanarModelHasTable23Values) {
  const Model m = load_model(std::string(SCOUT_SOURCE_DIR) + "/models/scout2_planar.lua",
                             "models/scout2_planar.lua");
  EXPECT_EQ(m.name, "scout2_planar");
  EXPECT_EQ(m.source, "models/scout2_planar.lua");
  EXPECT_TRUE(m.planar);
  EXPECT_DOUBLE_EQ(m.gravity_mps2, 9.81);
  EXPECT_DOUBLE_EQ(m.body.mass_kg, 23.0);
  EXPECT_DOUBLE_EQ(m.body.inertia_kgm2.z(), 1.091);  // pitch is about z
  EXPECT_DOUBLE_EQ(m.body.size_m.y(), 0.126);
  // 23 kg body + 2 legs of (0.60 + 0.22) kg = 24.64 kg.
  EXPECT_NEAR(m.total_mass_kg(), 24.64, 1e-12);
  ASSERT_EQ(m.legs.size(), 2u);
  EXPECT_EQ(m.legs[0].name, "front");
  EXPECT_EQ(m.legs[1].name, "back");
  EXPECT_EQ(m.leg_index("back"), 1);
  EXPECT_EQ(m.leg_index("middle"), -1);
  EXPECT_DOUBLE_EQ(m.legs[0].hip_m.x(), 0.3);
  EXPECT_DOUBLE_EQ(m.legs[1].hip_m.x(), -0.3);
  for (const LegModel& leg : m.legs) {
    SCOPED_TRACE(leg.name);
    EXPECT_DOUBLE_EQ(leg.hip_m.z(), 0.0);
    EXPECT_DOUBLE_EQ(leg.spring.stiffness_npm, 3600.0);
    EXPECT_DOUBLE_EQ(leg.spring.damping_nspm, 30.0);
    EXPECT_DOUBLE_EQ(leg.spring.rest_length_m, 0.323);
    EXPECT_DOUBLE_EQ(leg.toe.friction, 0.45);
    EXPECT_DOUBLE_EQ(leg.toe.elasticity, 0.8);
    EXPECT_EQ(leg.motor.count, 2);
    EXPECT_DOUBLE_EQ(leg.motor.belt_ratio, 48.0 / 28.0);
    EXPECT_DOUBLE_EQ(leg.hip_limit_rad, 0.0);  // not given: no mechanical limit
  }
}

// models/scout2.lua starts from base("scout2_planar.lua"): the base is found next to
// the file, whatever name the file is shown by in messages.
TEST(ModelLoader, BaseIsFoundNextToTheFileNotItsDisplayName) {
  const Model m = load_model(std::string(SCOUT_SOURCE_DIR) + "/models/scout2.lua", "3d");
  ASSERT_EQ(m.legs.size(), 4u);
  const Model planar =
      load_model(std::string(SCOUT_SOURCE_DIR) + "/models/scout2_planar.lua", "planar");
  EXPECT_EQ(m.legs[0].spring.pretension_n, planar.legs[0].spring.pretension_n / 2);
  EXPECT_EQ(m.legs[0].motor.terminal_resistance_ohm, planar.legs[0].motor.terminal_resistance_ohm);
  EXPECT_DOUBLE_EQ(m.total_mass_kg(), planar.total_mass_kg());
}

TEST(ModelLoader, SyntaxErrorNamesFileAndLine) {
  // Line 3 of the file holds "stiffness_npm = = 3600".
  const std::string error = load_error("syntax_error.lua");
  EXPECT_NE(error.find("tests/data/models/syntax_error.lua:3:"), std::string::npos) << error;
}

TEST(ModelLoader, MissingFieldNamesItsFullPath) {
  const std::string error = load_error("missing_stiffness.lua");
  EXPECT_NE(error.find("tests/data/models/missing_stiffness.lua"), std::string::npos) << error;
  EXPECT_NE(error.find("legs[1].spring.stiffness_npm"), std::string::npos) << error;
  EXPECT_NE(error.find("missing"), std::string::npos) << error;
}

TEST(ModelLoader, NegativeValueNamesTheField) {
  const std::string error = load_error("negative_damping.lua");
  EXPECT_NE(error.find("tests/data/models/negative_damping.lua"), std::string::npos) << error;
  EXPECT_NE(error.find("legs[1].spring.damping_nspm"), std::string::npos) << error;
  EXPECT_NE(error.find("-30"), std::string::npos) << error;
}

TEST(ModelLoader, MisspeltFieldIsNotAKnownField) {
  const std::string error = load_error("misspelt_pretension.lua");
  EXPECT_NE(error.find("legs[1].spring.pretention_n"), std::string::npos) << error;
  EXPECT_NE(error.find("not a known field"), std::string::npos) << error;
}

TEST(ModelLoader, ALegNameMustMakeAGoodLogColumn) {
  const std::string error = load_error("comma_leg_name.lua");
  EXPECT_NE(error.find("field 'legs[1].name' = 'front,left'"), std::string::npos) << error;
  EXPECT_NE(error.find("letters, digits and '_' only"), std::string::npos) << error;
}

TEST(ModelLoader, ErrorsNameTheFieldAndValueAsTheFileWritesThem) {
  std::string error = load_error("negative_pitch_inertia.lua");
  EXPECT_NE(error.find("field 'body.inertia_kgm2.pitch' must be a positive number (got -1)"),
            std::string::npos)
      << error;
  error = load_error("negative_hip_limit.lua");
  EXPECT_NE(error.find("field 'legs[1].hip_limit_deg' must be zero or positive (got -10)"),
            std::string::npos)
      << error;
}

TEST(ModelLoader, FileMustReturnATable) {
  const std::string error = load_error("returns_number.lua");
  EXPECT_NE(error.find("tests/data/models/returns_number.lua"), std::string::npos) << error;
  EXPECT_NE(error.find("must return a table"), std::string::npos) << error;
}

TEST(ModelLoader, MissingFileIsReported) {
  const std::string error = load_error("no_such_model.lua");
  EXPECT_NE(error.find("tests/data/models/no_such_model.lua"), std::string::npos) << error;
  EXPECT_NE(error.find("cannot open"), std::string::npos) << error;
}

}  // namespace
}  // namespace scout
