// A push on the body (engine/push.h): the force it gives each physics step, its bad
// values refused naming the field (in a file and from --set), and in the physics an
// impulse changes a body in flight's momentum by exactly itself.
#include "engine/push.h"

#include <gtest/gtest.h>

#include "bindings/model_loader.h"
#include "bindings/scenario_loader.h"
#include "engine/error.h"
#include "engine/runner.h"
#include "tests/test_util.h"

namespace scout {
namespace {

// N s, the sum of the force over the steps of dt from t0 to t1.
double impulse_delivered(const Push& p, double t0, double t1, double dt) {
  double j = 0;
  for (long k = 0; t0 + k * dt < t1; ++k) j += push_force_n(p, t0 + k * dt, dt).x() * dt;
  return j;
}

TEST(Push, AForceActsForItsDurationAndAnImpulseInOneStep) {
  Push force;
  force.t_s = 1.0;
  force.force_n = 120;
  force.duration_s = 0.05;
  EXPECT_NEAR(impulse_delivered(force, 0, 2, 1e-3), 6.0, 1e-9);    // 120 N x 50 ms
  EXPECT_NEAR(impulse_delivered(force, 0, 2, 2.5e-4), 6.0, 1e-9);  // at any dt
  EXPECT_EQ(push_force_n(force, 0.998, 1e-3).norm(), 0);
  Push impulse;
  impulse.t_s = 1.0;
  impulse.impulse_ns = 3;
  impulse.direction_deg = 90;  // straight up
  int steps = 0;
  for (long k = 0; k < 2000; ++k) steps += push_force_n(impulse, k * 1e-3, 1e-3).norm() > 0;
  EXPECT_EQ(steps, 1);
  EXPECT_NEAR(push_force_n(impulse, 1.0, 1e-3).y(), 3000, 1e-9);
  EXPECT_NEAR(push_force_n(impulse, 1.0, 1e-3).x(), 0, 1e-9);
  EXPECT_EQ(push_force_n(Push{}, 1.0, 1e-3).norm(), 0);  // t_s < 0: no push
}

TEST(Push, APushNeedsAForceOrAnImpulseNotBoth) {
  Push p;
  p.t_s = 1;
  EXPECT_NO_THROW(check_push(p, "s.lua"));  // neither: 0 N, a sweep's baseline
  EXPECT_EQ(push_force_n(p, 1.0, 1e-3).norm(), 0);
  p.force_n = 10;
  p.impulse_ns = 1;
  try {
    check_push(p, "s.lua");
    ADD_FAILURE() << "both accepted";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("push.force_n or push.impulse_ns"), std::string::npos);
  }
  p.impulse_ns = 0;
  EXPECT_NO_THROW(check_push(p, "s.lua"));
  p.t_s = -1;  // a force with no time: it would silently do nothing
  EXPECT_THROW(check_push(p, "s.lua"), ModelError);
  const test::CliResult r =
      test::scoutsim("check examples/bound_open_loop.lua --set push.force_n=50");
  EXPECT_NE(r.code, 0) << r.out;
  EXPECT_TRUE(test::has(r, "push.force_n is set but push.t_s is not")) << r.out;
}

TEST(Push, NonFiniteValuesAreRefusedNamingTheField) {
  for (const char* field :
       {"force_n", "duration_s", "impulse_ns", "direction_deg", "t_s", "forward_m", "up_m"}) {
    Scenario sc;
    std::string error;
    EXPECT_FALSE(set_scenario_value(sc, std::string("push.") + field, NAN, error)) << field;
    EXPECT_NE(error.find(std::string("'push.") + field + "'"), std::string::npos) << error;
    EXPECT_FALSE(set_scenario_value(sc, std::string("push.") + field, INFINITY, error)) << field;
  }
  const test::CliResult r =
      test::scoutsim("run examples/push_c2.lua --quiet --out /tmp/unused --set push.force_n=inf");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_TRUE(test::has(r, "push.force_n")) << r.out;
  const test::CliResult typo = test::scoutsim("check examples/push_c2.lua --set push.forse_n=10");
  EXPECT_NE(typo.code, 0) << typo.out;
  EXPECT_TRUE(test::has(typo, "push.forse_n")) << typo.out;
}

TEST(Push, AnImpulseChangesTheMomentumOfABodyInFlightByItself) {
  // The planar robot dropped from 1 m, pushed forward by 2 N s at 0.1 s while it falls:
  // its centre of mass gains 2 N s / total mass of forward speed (legs and all).
  Scenario sc = load_scenario("examples/bound_open_loop.lua");
  sc.duration_s = 0.2;
  sc.sim.initial.height_m = 1.0;
  sc.sim.push.t_s = 0.1;
  sc.sim.push.impulse_ns = 2;
  const Model model = load_model(sc.model_path, sc.model_path);
  const std::string dir = test::temp_dir("push_flight");
  test::run(sc, dir);
  const test::Csv log = test::read_csv(dir + "/log.csv");
  const size_t vx = log.column("vx");
  const double before = log.rows[90][vx], after = log.rows[150][vx];
  // The torso alone carries the push first; its share of the momentum spreads to the
  // legs through the joints: compare the torso's speed change with the whole robot's.
  const double dv_robot = 2.0 / model.total_mass_kg();
  EXPECT_NEAR(before, 0, 1e-9);
  EXPECT_GT(after, 0.9 * dv_robot);
  EXPECT_LT(after, 1.3 * dv_robot);
}

}  // namespace
}  // namespace scout
