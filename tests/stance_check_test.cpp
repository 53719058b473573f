// The simulated stance against the analytic model (thesis §2.3.1, Figs. 2-4 to 2-6):
// the engine, run as a user runs it, agrees with an independent derivation.
#include "engine/stance_check.h"

#include <gtest/gtest.h>

#include "tests/test_util.h"

namespace scout {
namespace {

struct Recorded {
  Model model;
  std::vector<StanceSample> samples;
};

// Runs a scenario and keeps a stance sample of `leg` for every tick.
Recorded record(const std::string& scenario, const std::string& leg) {
  const Scenario sc = load_scenario(scenario);
  Recorded r{load_model(sc.model_path, sc.model_path), {}};
  const int i = r.model.leg_index(leg);
  auto controller = make_lua_controller(sc.controller_path, sc.params);
  RunOptions opt;
  opt.write_files = false;
  opt.on_tick = [&](const Simulator& sim) { r.samples.push_back(stance_sample(sim.state(), i)); };
  run_scenario(sc, r.model, *controller, opt);
  return r;
}

const Recorded& c1_back() {
  static const Recorded r = record("examples/bound_open_loop.lua", "back");
  return r;
}

// Samples made by the analytic model itself, with a torque step at tick 30: the check
// must then find no difference at all, which it can only if each tick's torque is
// applied over that tick (a sample holds the state at the end of its tick).
TEST(StanceCheck, TicksAndTorquesLineUp) {
  const Model model_file = load_model("models/scout2_planar.lua", "models/scout2_planar.lua");
  const StanceParams p = stance_params(model_file, model_file.leg_index("back"));
  const Eigen::Vector2d toe_centre(0.1, p.toe_radius_m);  // m, world frame, at touchdown
  const Eigen::Vector2d origin = toe_centre - Eigen::Vector2d(0, p.toe_radius_m);
  StanceState model;  // leg vertical at touchdown, in the model's frame
  model.pos_m = Eigen::Vector2d(0, p.toe_radius_m) + Eigen::Vector2d(0.3, 0.303);
  model.vel_mps = {1.0, -0.6};
  auto sample = [&](int k, double torque_nm) {
    StanceSample x;
    x.t_s = 1.0 + 0.001 * k;
    x.body = model;
    x.body.pos_m += origin;
    x.body.toe_x_m = 0;  // what a simulation gives: the check rolls its own toe
    x.toe_m = toe_centre + Eigen::Vector2d(model.toe_x_m, 0);
    x.leg_down = x.leg_contact = k > 0;
    x.sim_leg = stance_leg(p, model);
    x.torque_nm = torque_nm;
    return x;
  };
  std::vector<StanceSample> samples = {sample(0, 0), sample(1, 0)};  // flight, touchdown
  for (int k = 2; k < 60; ++k) {
    const double torque_nm = k < 30 ? -40.0 : 20.0;  // applied during tick k
    for (int i = 0; i < 10; ++i) model = stance_step(p, model, torque_nm, 0.0001);
    samples.push_back(sample(k, torque_nm));
  }
  const StanceComparison c = compare_stance(p, samples, 0.0);
  ASSERT_TRUE(c.found);
  EXPECT_EQ(c.rows.size(), 59u);
  for (const double pct : {c.length_pct, c.length_rate_pct, c.pitch_pct, c.pitch_rate_pct,
                           c.leg_angle_pct, c.leg_rate_pct})
    EXPECT_LT(pct, 1e-6);
}

TEST(StanceCheck, FindsASingleLegStanceAndFollowsItToLiftOff) {
  const Recorded& r = c1_back();
  const StanceParams p = stance_params(r.model, r.model.leg_index("back"));
  const StanceComparison c = compare_stance(p, r.samples, 5.0);
  ASSERT_TRUE(c.found);
  EXPECT_GE(c.touchdown_s, 5.0);
  EXPECT_GT(c.liftoff_s - c.touchdown_s, 0.08);  // a C1 back stance lasts ~0.13 s
  EXPECT_LT(c.liftoff_s - c.touchdown_s, 0.2);
  EXPECT_EQ(c.rows.size(), std::lround((c.liftoff_s - c.touchdown_s) / 0.001) + 1);
  EXPECT_FALSE(compare_stance(p, r.samples, 20.0).found);  // after the run's end
}

// The thesis found Working Model within 0.52-6.8 % of full scale of its equations
// (Figs. 2-4 to 2-6; leg length 0.52, its rate 0.65, pitch 0.9, pitch rate 2.4, leg
// angle 2.1, leg rate 6.8 %), the gaps coming from the legs' mass that the equations
// leave out. Ours must be as close as the thesis's worst, for several stances of the
// steady bound. Measured: 1.0, 4.5-5.0, 2.9-3.1, 2.5-2.6, 3.4-3.5 and 4.1 %.
TEST(StanceCheck, Figs2_4To2_6TheSimulatedBackStanceFollowsTheEquations) {
  const Recorded& r = c1_back();
  const StanceParams p = stance_params(r.model, r.model.leg_index("back"));
  constexpr double kThesisWorst_pct = 6.8;
  for (const double after_s : {5.0, 6.0, 7.0, 8.0}) {
    const StanceComparison c = compare_stance(p, r.samples, after_s);
    ASSERT_TRUE(c.found) << after_s;
    for (const double pct : {c.length_pct, c.length_rate_pct, c.pitch_pct, c.pitch_rate_pct,
                             c.leg_angle_pct, c.leg_rate_pct})
      EXPECT_LT(pct, kThesisWorst_pct) << "stance after " << after_s << " s";
    EXPECT_LT(c.length_pct, 1.5) << after_s;  // the spring law itself: tight
  }
}

// Broken physics shows: a spring twice as stiff in the model parts it from the engine.
TEST(StanceCheck, AWrongSpringInTheModelIsSeen) {
  const Recorded& r = c1_back();
  StanceParams p = stance_params(r.model, r.model.leg_index("back"));
  p.stiffness_npm *= 2;
  const StanceComparison c = compare_stance(p, r.samples, 5.0);
  EXPECT_GT(c.length_pct, 10);
}

// Figs. 2-7 to 2-9: in flight the body is a projectile but for the swinging legs. The
// C1 flights here are short (7-9 ms after each back stance; the thesis's full scale of
// 0.08 m forward suggests longer ones), so the errors stay far under the thesis's.
TEST(StanceCheck, Figs2_7To2_9TheFlightFollowsAProjectile) {
  const Recorded& r = c1_back();
  for (const double after_s : {5.0, 6.0, 7.0}) {
    const StanceComparison stance =
        compare_stance(stance_params(r.model, r.model.leg_index("back")), r.samples, after_s);
    const FlightComparison f = flight_after(stance, r.samples, 9.81);
    ASSERT_TRUE(f.found) << after_s;
    EXPECT_GT(f.touchdown_s - f.liftoff_s, 0.004) << after_s;
    EXPECT_LT(f.touchdown_s - f.liftoff_s, 0.05) << after_s;
    // As for the stances: every error within the thesis's worst (10.52 %, its pitch);
    // measured 2.4-2.6 % on the height since the legs land at their angles (the
    // thesis: 2.08 %), far less on pitch and forward position.
    EXPECT_LT(f.pitch_pct, 10.52) << after_s;
    EXPECT_LT(f.forward_pct, 10.52) << after_s;
    EXPECT_LT(f.height_pct, 10.52) << after_s;
    // Without gravity the projectile leaves the body behind: the check would see it.
    EXPECT_GT(compare_flight(r.samples, stance.liftoff_s, 0.0).height_pct, 2.08) << after_s;
  }
}

TEST(StanceCheck, CsvHasAHeaderAndARowPerTick) {
  const Recorded& r = c1_back();
  const StanceComparison c =
      compare_stance(stance_params(r.model, r.model.leg_index("back")), r.samples, 5.0);
  const std::string csv = stance_csv(c);
  EXPECT_EQ(csv.rfind("t,sim_len_m,model_len_m,", 0), 0u);
  EXPECT_EQ(static_cast<size_t>(std::count(csv.begin(), csv.end(), '\n')), c.rows.size() + 1);
}

}  // namespace
}  // namespace scout
