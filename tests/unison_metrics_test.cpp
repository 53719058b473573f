// Legs in unison (engine/unison_metrics.h): touchdown and lift-off spreads per ground
// phase, overlapping stances, and the longest stretch of phases in unison.
#include "engine/unison_metrics.h"

#include <gtest/gtest.h>

#include "tests/test_util.h"

namespace scout {
namespace {

// Feeds the recorder one tick per millisecond; `front` and `back` say which toes are
// down over [from, to) in ms.
struct Feed {
  UnisonRecorder& rec;
  State s;
  long ms = 0;
  void until(long to_ms, bool front, bool back) {
    for (; ms < to_ms; ++ms) {
      s.t_s = ms * 0.001;
      s.legs[0].toe_contact = front;
      s.legs[1].toe_contact = back;
      rec.record(s);
    }
  }
};

TEST(UnisonMetrics, MeasuresSpreadsOverlapAndTheLongestStretch) {
  const Model m = load_model("models/scout2_planar.lua", "models/scout2_planar.lua");
  UnisonRecorder rec(m, 0.02);
  Feed f{rec, State{}};
  f.s.legs.resize(2);
  f.until(100, false, false);
  // Phase 1 (100-300 ms): front at 100, back at 110 (10 ms), lift-offs 280 / 300.
  f.until(110, true, false);
  f.until(280, true, true);
  f.until(300, false, true);
  f.until(400, false, false);
  // Phase 2 (400-600 ms): back at 400, front at 415 (15 ms), both leave at 600.
  f.until(415, false, true);
  f.until(600, true, true);
  f.until(700, false, false);
  // Phase 3 (700-950 ms): a bound: front 700-800, back 800-950, never both down at once.
  f.until(800, true, false);
  f.until(950, false, true);
  f.until(1000, false, false);
  // Phase 4 (1000-1200 ms): both down, 30 ms apart: complete, overlapping, too spread.
  f.until(1030, true, false);
  f.until(1200, true, true);
  f.until(1300, false, false);

  const UnisonSummary all = rec.finish(0);
  EXPECT_EQ(all.phases, 4);
  EXPECT_EQ(all.complete, 4);
  EXPECT_EQ(all.overlapping, 3);  // not the bound
  EXPECT_EQ(all.in_unison, 2);
  EXPECT_NEAR(all.touchdown_spread_max_s, 0.100, 1e-9);  // the bound's 100 ms
  EXPECT_NEAR(all.touchdown_spread_mean_s, (0.010 + 0.015 + 0.100 + 0.030) / 4, 1e-9);
  EXPECT_NEAR(all.liftoff_spread_max_s, 0.150, 1e-9);  // the bound: front left at 800
  // Phases 1 and 2 in a row: from 100 ms to the first flight tick after phase 2.
  EXPECT_NEAR(all.longest_unison_s, 0.500, 1e-9);
  EXPECT_NEAR(all.longest_unison_from_s, 0.100, 1e-9);
  // Ticks with a toe down: 200 + 200 + 250 + 200 = 850, all down 170 + 185 + 0 + 170.
  EXPECT_NEAR(all.all_down_fraction, 525.0 / 850.0, 1e-9);
  EXPECT_NEAR(all.flight_fraction, (100.0 + 100 + 100 + 50) / (850.0 + 350), 1e-9);

  const UnisonSummary late = rec.finish(0.7);  // phases ending at or after 0.7 s
  EXPECT_EQ(late.phases, 2);
  EXPECT_EQ(late.in_unison, 0);
  EXPECT_NEAR(late.touchdown_spread_max_s, 0.100, 1e-9);
  EXPECT_NEAR(late.longest_unison_s, 0.500, 1e-9);  // the stretch covers the whole run
  EXPECT_NE(unison_json(all).find("\"in_unison\": 2"), std::string::npos);
}

TEST(UnisonMetrics, APhaseStillOpenAtTheEndIsLeftOut) {
  const Model m = load_model("models/scout2_planar.lua", "models/scout2_planar.lua");
  UnisonRecorder rec(m);
  Feed f{rec, State{}};
  f.s.legs.resize(2);
  f.until(50, false, false);
  f.until(200, true, true);  // the run ends standing
  const UnisonSummary u = rec.finish(0);
  EXPECT_EQ(u.phases, 0);
  EXPECT_EQ(u.longest_unison_s, 0);
}

}  // namespace
}  // namespace scout
