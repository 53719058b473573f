// `scoutsim plot DIR` on a sweep folder (tools/plot_sweep.py): a figure per summary
// field against the varied values, a line for one name and a heat map for two, with
// crashed runs (red crosses) and failed ones (grey squares) marked.
#include <gtest/gtest.h>

#include <filesystem>

#include "render/png_io.h"
#include "tests/test_util.h"

namespace scout {
namespace {

using test::CliResult;
using test::has;
using test::scoutsim;

// Pixels of `path` within 12 of the colour (r, g, b).
long pixels_of(const std::string& path, int r, int g, int b) {
  const render::Image img = render::read_png(path);
  long n = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const auto p = img.at(x, y);
      n += std::abs(p.r - r) < 12 && std::abs(p.g - g) < 12 && std::abs(p.b - b) < 12;
    }
  return n;
}

std::string sweep(const std::string& name, const std::string& vary) {
  const std::string dir = test::temp_dir(name);
  const CliResult r = scoutsim("sweep examples/bound_open_loop.lua --duration 1.2 --quiet " + vary +
                               " --out " + dir);
  EXPECT_EQ(r.code, 0) << r.out;
  return dir;
}

// A back leg landing at 0 deg stubs its toe within 0.93 s: a crashed run.
TEST(PlotSweep, OneNameGivesALinePerFigureWithCrashesMarked) {
  const std::string dir = sweep("plot_sweep_line", "--vary touchdown_back_deg=0,9,18");
  const CliResult r = scoutsim("plot " + dir + " --figure max_abs_pitch_deg --figure distance_m");
  ASSERT_EQ(r.code, 0) << r.out;
  for (const char* f : {"sweep_max_abs_pitch_deg.png", "sweep_distance_m.png"}) {
    const std::string png = dir + "/plots/" + f;
    ASSERT_TRUE(has(r, png)) << r.out;
    EXPECT_GT(pixels_of(png, 0xc0, 0x39, 0x2b), 40) << png;  // the red cross of run 0
  }
  const std::string manifest = test::read_file(dir + "/plots/plots.json");
  EXPECT_TRUE(has(CliResult{0, manifest}, "\"title\": \"distance_m against touchdown_back_deg\""));
  EXPECT_TRUE(has(CliResult{0, manifest}, "\"xlabel\": \"touchdown_back_deg [deg]\""));
  EXPECT_TRUE(has(CliResult{0, manifest}, "\"ylabel\": \"distance_m [m]\""));
  EXPECT_FALSE(has(CliResult{0, manifest}, "\"fits\": false")) << manifest;
}

TEST(PlotSweep, TwoNamesGiveAHeatMapWithFailedRunsMarked) {
  const std::string dir =
      sweep("plot_sweep_heat", "--vary touchdown_back_deg=0,18 --vary angle_mode=leg,hip,bogus");
  const CliResult r = scoutsim("plot " + dir);
  ASSERT_EQ(r.code, 0) << r.out;
  const std::string png = dir + "/plots/sweep_mean_speed_mps.png";
  ASSERT_TRUE(has(r, png)) << r.out;
  EXPECT_TRUE(std::filesystem::exists(dir + "/plots/sweep_pitch_period_s.png"));
  EXPECT_GT(pixels_of(png, 0x7f, 0x8c, 0x8d), 100);  // the grey squares of 'bogus'
  EXPECT_GT(pixels_of(png, 0xc0, 0x39, 0x2b), 40);   // the crossed crashed cells
  const std::string manifest = test::read_file(dir + "/plots/plots.json");
  EXPECT_TRUE(has(CliResult{0, manifest},
                  "\"title\": \"mean_speed_mps over touchdown_back_deg and angle_mode\""));
}

TEST(PlotSweep, AnUnknownFigureIsRefusedNamingTheColumns) {
  const std::string dir = sweep("plot_sweep_bad", "--vary friction=0.4,0.5");
  const CliResult r = scoutsim("plot " + dir + " --figure speed");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_TRUE(has(r, "scoutsim plot: error: no figure 'speed' in " + dir +
                         "/results.csv (it has: sim_time_s, "))
      << r.out;
  EXPECT_FALSE(std::filesystem::exists(dir + "/plots"));
}

}  // namespace
}  // namespace scout
