// The summary's figures from a synthetic run (engine/summary.h): which part of a run
// they are measured over, and the cycles they count.
#include "engine/summary.h"

#include <gtest/gtest.h>

#include <cmath>

#include "bindings/model_loader.h"

namespace scout {
namespace {

const Model& planar() {
  static const Model m =
      load_model(std::string(SCOUT_SOURCE_DIR) + "/models/scout2_planar.lua", "planar");
  return m;
}

// duration_s at 1 kHz: the body runs at speed_a_mps until switch_s, then at
// speed_b_mps; it pitches 5 deg at 3 Hz, and the front leg lands every 0.25 s.
Summary synthetic_run(double duration_s, double switch_s, double speed_a_mps, double speed_b_mps) {
  SummaryRecorder rec(planar());
  State s;
  s.legs.resize(2);
  Command cmd;
  double x = 0;
  const long ticks = std::lround(duration_s * 1000);
  for (long k = 0; k <= ticks; ++k) {
    const double t = k * 0.001;
    s.t_s = t;
    x += 0.001 * (t < switch_s ? speed_a_mps : speed_b_mps);
    s.body.pos_m = Eigen::Vector3d(x, 0.3 + 0.01 * std::sin(2 * M_PI * 4 * t), 0);
    s.body.pitch_rad = 5 * M_PI / 180 * std::sin(2 * M_PI * 3 * t);
    const bool stance = k % 250 < 100;
    s.legs[0].sensor.phase = stance ? LegPhase::loading : LegPhase::flight;
    rec.record(s, cmd);
  }
  Summary out;
  rec.finish(out);
  return out;
}

TEST(Summary, AShortRunIsMeasuredOverItsSecondHalf) {
  const Summary s = synthetic_run(20, 8, 1.0, 2.0);  // window 10..20 s: all at 2 m/s
  EXPECT_NEAR(s.mean_speed_mps, 2.0, 1e-3);
  const Summary mixed = synthetic_run(20, 15, 1.0, 2.0);  // half of the window at each
  EXPECT_NEAR(mixed.mean_speed_mps, 1.5, 1e-3);
  EXPECT_NEAR(mixed.pitch_amplitude_deg, 5.0, 0.05);
  EXPECT_NEAR(mixed.pitch_period_s, 1.0 / 3, 1e-3);
  EXPECT_NEAR(mixed.distance_m, 15 * 1.0 + 5 * 2.0, 2e-3);
}

TEST(Summary, ALongRunIsMeasuredOverItsLastMinuteOnly) {
  // 200 s: over the second half (100..200 s) the mean would be 1.6 m/s; over the last
  // 60 s it is 2 m/s.
  const Summary s = synthetic_run(200, 140, 1.0, 2.0);
  EXPECT_NEAR(steady_window_start_s(200), 140, 1e-12);
  EXPECT_NEAR(s.mean_speed_mps, 2.0, 1e-3);
  EXPECT_NEAR(s.cycle_speed_mean_mps, 2.0, 1e-3);
  EXPECT_NEAR(s.distance_m, 140 * 1.0 + 60 * 2.0, 2e-3);
}

TEST(Summary, EveryCycleOfTheWholeRunHasItsPeak) {
  const Summary s = synthetic_run(200, 140, 1.0, 2.0);
  // A touchdown every 0.25 s from t = 0 (the first tick is in stance) to 200 s: 801,
  // so 800 closed cycles.
  ASSERT_EQ(s.cycle_start_s.size(), 800u);
  ASSERT_EQ(s.cycle_peak_heights_m.size(), s.cycle_start_s.size());
  EXPECT_NEAR(s.cycle_start_s.front(), 0.0, 1e-9);
  EXPECT_NEAR(s.cycle_start_s.back(), 199.75, 1e-9);
  for (double h : s.cycle_peak_heights_m) EXPECT_NEAR(h, 0.31, 1e-4);
}

}  // namespace
}  // namespace scout
