// Touchdown angles (engine/touchdown_metrics.h): the target logged by the controller
// against the leg angle at the toe's first contact after flight.
#include "engine/touchdown_metrics.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/test_util.h"

namespace scout {
namespace {

constexpr double kDeg = M_PI / 180;

TEST(TouchdownMetrics, ComparesTheTargetWithTheAngleAtFirstContact) {
  const Model m = load_model("models/scout2_planar.lua", "models/scout2_planar.lua");
  TouchdownRecorder rec(m);
  Command cmd;
  cmd.channels = {{"target_leg_front_deg", 22.0}};
  State s;
  s.legs.resize(2);
  auto tick = [&](double t, bool contact, double gamma_deg) {
    s.t_s = t;
    s.legs[0].toe_contact = contact;
    s.legs[0].leg_angle_rad = gamma_deg * kDeg;
    rec.record(s, cmd);
  };
  tick(0.0, false, 10);  // in the air
  tick(0.1, true, 20);   // lands 2 deg short
  tick(0.2, true, 0);    // still down: no second landing
  tick(0.3, false, 15);
  tick(0.6, true, 22.5);  // lands 0.5 deg long
  const std::vector<TouchdownAngles> all = rec.finish(0);
  ASSERT_EQ(all.size(), 2u);
  EXPECT_TRUE(all[0].measured);
  EXPECT_FALSE(all[1].measured);  // no channel for the back leg
  EXPECT_EQ(all[0].count, 2);
  EXPECT_NEAR(all[0].target_mean_deg, 22, 1e-9);
  EXPECT_NEAR(all[0].achieved_mean_deg, 21.25, 1e-9);
  EXPECT_NEAR(all[0].mean_miss_deg, 1.25, 1e-9);
  EXPECT_NEAR(all[0].worst_miss_deg, 2, 1e-9);
  const std::vector<TouchdownAngles> late = rec.finish(0.5);
  EXPECT_EQ(late[0].count, 1);
  EXPECT_NEAR(late[0].worst_miss_deg, 0.5, 1e-9);
  EXPECT_NEAR(late[0].min_leg_angle_deg, 20, 1e-9);  // over the whole run
  EXPECT_NE(touchdown_json(all).find("\"front\": {\"angle\": \"leg\", \"count\": 2"),
            std::string::npos);
}

}  // namespace
}  // namespace scout
