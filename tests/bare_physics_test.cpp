// The bare physics loop of `scoutsim bench` (engine/bare_physics.h): replaying a run's
// applied torques must retrace the run, or the two loops would not be timed on the
// same motion.
#include "engine/bare_physics.h"

#include <gtest/gtest.h>

#include "tests/test_util.h"

namespace scout {
namespace {

TEST(BarePhysics, ReplayingARunsTorquesRetracesTheRun) {
  Scenario sc = load_scenario(std::string(SCOUT_SOURCE_DIR) + "/examples/bound_open_loop.lua");
  sc.duration_s = 3;
  const Model model = load_model(sc.model_path, sc.model_path);
  auto controller = make_lua_controller(sc.controller_path, sc.params, 1);
  std::vector<std::vector<double>> torques;
  RunOptions ro;
  ro.write_files = false;
  double x = 0, pitch = 0;
  ro.on_tick = [&](const Simulator& sim) {
    torques.push_back(applied_torques_nm(sim.last_tick()));
    x = sim.state().body.pos_m.x();
    pitch = sim.state().body.pitch_rad;
  };
  const Summary s = run_scenario(sc, model, *controller, ro);
  ASSERT_GT(s.distance_m, 1.0);  // it bounded
  const Simulator sim = make_simulator(sc, model);
  const BareRun bare = run_bare_physics(model, sim.config().initial,
                                        sim.physics().ground_friction(), torques, 1, 0.001);
  EXPECT_EQ(bare.steps, static_cast<long>(torques.size()));
  EXPECT_DOUBLE_EQ(bare.final_x_m, x);
  EXPECT_DOUBLE_EQ(bare.final_pitch_rad, pitch);
}

}  // namespace
}  // namespace scout
