// model.json, the geometry a run's folder keeps for the replay page: log-frame hips,
// sizes from the model, written by every run.
#include "engine/model_json.h"

#include <gtest/gtest.h>

#include "render/view_page.h"
#include "tests/test_util.h"

namespace scout {
namespace {

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(ModelJson, TheThreeDModelsHipsInTheLogFrame) {
  const Model m = load_model("models/scout2.lua", "models/scout2.lua");
  const std::string j = model_json(m);
  EXPECT_TRUE(has(j, "\"planar\": false")) << j;
  EXPECT_TRUE(has(j, "\"length_m\": 0.6")) << j;
  // front_left is ahead of the centre and on the left (the log's +y).
  EXPECT_TRUE(has(j, "{\"name\": \"front_left\", \"hip\": {\"forward_m\": 0.3, \"left_m\": 0.25,"))
      << j;
  EXPECT_TRUE(
      has(j, "{\"name\": \"back_right\", \"hip\": {\"forward_m\": -0.3, \"left_m\": -0.25,"))
      << j;
  EXPECT_EQ(render::model_json_leg_names(j, "model.json"),
            (std::vector<std::string>{"front_left", "front_right", "back_left", "back_right"}));
}

TEST(ModelJson, AOneLeggedHopper) {
  const Model m = load_model("models/hopper.lua", "models/hopper.lua");
  const std::string j = model_json(m);
  EXPECT_TRUE(has(j, "\"planar\": true")) << j;
  EXPECT_TRUE(has(j, "\"rest_length_m\": 0.4, \"travel_m\": 0.15, \"toe_radius_m\": 0.02")) << j;
  EXPECT_EQ(render::model_json_leg_names(j, "model.json"), (std::vector<std::string>{"leg"}));
}

TEST(ModelJson, EveryRunWritesItBesideTheLog) {
  Scenario sc = load_scenario("examples/hopper_drop.lua");
  sc.duration_s = 0.05;
  const std::string dir = test::temp_dir("model_json_run");
  test::run(sc, dir);
  const Model m = load_model(sc.model_path, sc.model_path);
  EXPECT_EQ(test::read_file(dir + "/model.json"), model_json(m));
  EXPECT_FALSE(std::filesystem::exists(dir + "/model.json.partial"));
}

}  // namespace
}  // namespace scout
