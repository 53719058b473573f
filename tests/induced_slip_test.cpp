// The induced-slip experiment of thesis Fig. 2-16, run from examples/induced_slip.lua:
// slip prevention off and -80 N m on the stance legs for 60 ms at t = 4 s and 7 s.
// The thesis shows the slip, its detection, the recovery torque and the run going
// on; these tests assert each of those on the simulation's own log.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "tests/test_util.h"

namespace scout {
namespace {

using test::Csv;

struct SlipRun {
  Summary summary;
  Csv log;
};

SlipRun run_kicks(const std::string& name, bool recovery) {
  Scenario sc = load_scenario("examples/induced_slip.lua");
  sc.sim.native.slip_detect.recovery = recovery;
  sc.failure.stop_after_s = -1;  // the log covers both kicks even if a run fails
  const std::string dir = test::temp_dir(name);
  SlipRun r;
  r.summary = test::run(sc, dir);
  r.log = test::read_csv(dir + "/log.csv");
  return r;
}

const SlipRun& with_recovery() {
  static const SlipRun r = run_kicks("induced_slip", true);
  return r;
}

// Back-toe sliding distance (m) in the 150 ms after each kick.
double slip_after_kicks_m(const Csv& log) {
  const size_t slip = log.column("back_true_slip"), v = log.column("back_toe_slip_mps");
  double d = 0;
  for (double t0 : {4.0, 7.0})
    for (size_t i = size_t(t0 * 1000); i < size_t(t0 * 1000) + 150; ++i)
      if (log.rows[i][slip] != 0) d += std::abs(log.rows[i][v]) * 0.001;
  return d;
}

TEST(InducedSlip, EachKickSlipsIsDetectedAndRecovered) {
  const Csv& log = with_recovery().log;
  const size_t slip = log.column("back_true_slip"), det = log.column("back_detect_rate"),
               rec = log.column("back_recovering"), cmd = log.column("back_cmd_nm"),
               tq = log.column("back_torque_nm");
  for (double t0 : {4.0, 7.0}) {
    long first_slip = -1, first_detect = -1, recovering = 0, cut = 0;
    for (size_t i = size_t(t0 * 1000) - 10; i < size_t(t0 * 1000) + 100; ++i) {
      const auto& row = log.rows[i];
      if (row[slip] != 0 && first_slip < 0) first_slip = long(i);
      if (row[det] != 0 && first_detect < 0) first_detect = long(i);
      recovering += row[rec] != 0;
      cut += row[cmd] < -79 && row[tq] > -60;  // -80 asked, far less applied
    }
    EXPECT_GE(first_slip, 0) << "no slip at " << t0;
    EXPECT_GE(first_detect, 0) << "no detection at " << t0;
    EXPECT_LE(first_detect - first_slip, 20) << "late detection at " << t0;
    EXPECT_GT(recovering, 5) << t0;
    EXPECT_GT(cut, 5) << t0;
  }
}

TEST(InducedSlip, GeometricVelocityAndAccelerationDisagreeOnlyWhileSlipping) {
  // Fig. 2-16 middle and bottom: the geometric forward velocity leaves the true one
  // and the two accelerations part at the slip, and agree again after.
  const Csv& log = with_recovery().log;
  const size_t vx = log.column("vx"), geo = log.column("back_geo_speed_mps"),
               st = log.column("back_stance"), slip = log.column("back_true_slip"),
               ag = log.column("back_geo_accel_mps2"), an = log.column("newton_accel_mps2");
  double worst_slip_v = 0, worst_slip_a = 0;
  std::vector<double> calm_v;
  for (size_t i = 3000; i < log.rows.size(); ++i) {
    const auto& row = log.rows[i];
    if (row[st] == 0) continue;
    if (row[slip] != 0) {
      worst_slip_v = std::max(worst_slip_v, std::abs(row[geo] - row[vx]));
      worst_slip_a = std::max(worst_slip_a, std::abs(row[ag] - row[an]));
    } else {
      calm_v.push_back(std::abs(row[geo] - row[vx]));
    }
  }
  std::sort(calm_v.begin(), calm_v.end());
  EXPECT_GT(worst_slip_v, 0.3);
  EXPECT_GT(worst_slip_a, 50);
  EXPECT_LT(calm_v[calm_v.size() / 2], 0.05);  // median in grip: the estimate is right
}

TEST(InducedSlip, RecoveryCutsTheSlipAndTheBoundGoesOn) {
  const SlipRun& on = with_recovery();
  const SlipRun off = run_kicks("induced_slip_norec", false);
  EXPECT_FALSE(on.summary.crashed);
  // Back to the Fig. 2-17 bound: the speed of the same bound without kicks.
  EXPECT_NEAR(on.summary.mean_speed_mps,
              test::run_example("bound_open_loop").summary.mean_speed_mps, 0.1);
  EXPECT_LT(slip_after_kicks_m(on.log), slip_after_kicks_m(off.log) / 3);
}

TEST(InducedSlip, DetectorsScoredAgainstTheTrueSlips) {
  const Summary& s = with_recovery().summary;
  for (const LegSummary& leg : s.legs) {
    EXPECT_GT(leg.slip_events, 0) << leg.name;
    for (int m = 0; m < 2; ++m) {
      EXPECT_LE(leg.true_detections[m], leg.detections[m]);
      // Re-measured with the flight servo on the true leg-angle error (docs/results.md):
      // precision 1.0 but 0.86 (back, acceleration), recall 0.10-0.87; most of the
      // short skids at touchdown go unseen by the hip-rate method.
      EXPECT_GE(leg.precision[m], 0.85) << leg.name << " method " << m;
      EXPECT_GE(leg.recall[m], 0.1) << leg.name << " method " << m;
    }
  }
}

}  // namespace
}  // namespace scout
