// `scoutsim tune` on short real runs: the first stage on the pool and the local
// search after it, history.csv and tune.json consistent with each other and with the
// runs, and the errors before any run.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "tests/test_util.h"

namespace scout {
namespace {

using test::CliResult;
using test::has;
using test::scoutsim;
namespace fs = std::filesystem;

std::vector<std::vector<std::string>> rows(const std::string& path) {
  std::vector<std::vector<std::string>> out;
  std::stringstream ss(test::read_file(path));
  for (std::string line; std::getline(ss, line);) {
    std::vector<std::string> cells;
    std::stringstream ls(line);
    for (std::string c; std::getline(ls, c, ',');) cells.push_back(c);
    out.push_back(cells);
  }
  return out;
}

TEST(TuneCommand, FirstStageThenLocalSearchAndTheBestIsTheLowestScore) {
  const std::string dir = test::temp_dir("tune_search");
  const CliResult r = scoutsim(
      "tune examples/bound_open_loop.lua --duration 1 --vary stance_torque_back_nm=-45:-25 "
      "--vary touchdown_back_deg=14:22 --maximize distance_m "
      "--constraint 'pitch_amplitude_deg<=20' --samples 4 --evals 9 --jobs 2 --out " +
      dir);
  ASSERT_EQ(r.code, 0) << r.out;
  const auto h = rows(dir + "/history.csv");
  ASSERT_EQ(h[0],
            (std::vector<std::string>{"run", "stage", "stance_torque_back_nm", "touchdown_back_deg",
                                      "score", "feasible", "satisfied", "distance_m",
                                      "pitch_amplitude_deg", "status", "error", "dir"}));
  ASSERT_GE(h.size(), 6u);  // the 4 of the first stage and some of the search
  ASSERT_LE(h.size(), 10u);
  size_t best = 1;
  for (size_t i = 1; i < h.size(); ++i) {
    EXPECT_EQ(h[i][1], i <= 4 ? "\"lhs\"" : "\"local\"") << i;
    const double torque = std::stod(h[i][2]), angle = std::stod(h[i][3]);
    EXPECT_TRUE(torque >= -45 && torque <= -25 && angle >= 14 && angle <= 22) << i;
    if (h[i][9] == "\"ok\"") {  // maximising: the score is minus the distance
      EXPECT_DOUBLE_EQ(std::stod(h[i][4]), -std::stod(h[i][7])) << i;
    }
    if (std::stod(h[i][4]) < std::stod(h[best][4])) best = i;
  }
  const nlohmann::json tune = nlohmann::json::parse(test::read_file(dir + "/tune.json"));
  EXPECT_EQ("\"" + tune["best"]["dir"].get<std::string>() + "\"", h[best][11]);
  EXPECT_DOUBLE_EQ(tune["best"]["score"].get<double>(), std::stod(h[best][4]));
  EXPECT_DOUBLE_EQ(tune["best"]["values"]["stance_torque_back_nm"].get<double>(),
                   std::stod(h[best][2]));
  EXPECT_EQ(tune["evaluations"].get<size_t>(), h.size() - 1);
  // The best run's folder is an ordinary run with that distance.
  const nlohmann::json summary = nlohmann::json::parse(
      test::read_file(dir + "/" + tune["best"]["dir"].get<std::string>() + "/summary.json"));
  EXPECT_DOUBLE_EQ(summary["distance_m"].get<double>(), std::stod(h[best][7]));
  EXPECT_TRUE(has(r, "tune: best of " + std::to_string(h.size() - 1) + " runs: ")) << r.out;
}

// Ctrl-C during the first stage: the runs end, what was found is written, exit 130.
TEST(TuneCommand, InterruptWritesWhatWasFoundAndExits130) {
  const std::string dir = test::temp_dir("tune_interrupt");
  const CliResult r =
      test::shell(std::string(SCOUTSIM_BIN) +
                  " tune examples/bound_open_loop.lua --duration 400 --vary friction=0.4:0.6 "
                  "--maximize distance_m --samples 2 --jobs 2 --quiet --out " +
                  dir + " & pid=$!; " + test::wait_for_file(dir + "/runs/0001/log.csv.partial") +
                  "kill -INT $pid; wait $pid; echo \"code $?\"");
  EXPECT_TRUE(has(r, "code 130")) << r.out;
  EXPECT_TRUE(has(r, "tune: best of 2 runs: ")) << r.out;
  const nlohmann::json tune = nlohmann::json::parse(test::read_file(dir + "/tune.json"));
  EXPECT_TRUE(tune["stopped"].get<bool>());
  EXPECT_EQ(tune["best"]["status"].get<std::string>(), "interrupted");
  EXPECT_FALSE(tune["best"]["feasible"].get<bool>());
}

TEST(TuneCommand, BadGoalsAndRangesAreOneLineBeforeAnyRun) {
  const std::string dir = test::temp_dir("tune_bad");
  const std::string base = "tune examples/bound_open_loop.lua --out " + dir + " ";
  const struct {
    std::string args, message;
  } cases[] = {
      {"--vary friction=0.4:0.6 --target mean_sped_mps=1.5",
       "scoutsim: tune: --target mean_sped_mps: no such figure in a run's summary"},
      {"--vary friction=0.4:0.6 --maximize crash_reason", "--maximize crash_reason: no such"},
      {"--vary friction=0.4:0.6 --target mean_speed_mps=1.5 --constraint \"pitch<=6\"",
       "--constraint pitch: no such figure"},
      {"--vary friction=0.4:0.6", "tune needs --target FIELD=VALUE, --maximize"},
      {"--vary friction=0.4,0.6 --maximize distance_m", "tune needs a range LO:HI"},
      {"--vary frictio=0.4:0.6 --maximize distance_m", "--vary frictio=0.4: unknown setting"},
      {"--vary friction=0.4:0.6 --maximize distance_m --samples 9 --evals 5",
       "--evals 5 is fewer than the first stage's 9 runs"},
      {"--vary friction=0.4:0.6 --target mean_speed_mps=1.5+-x", "the tolerance must be"},
  };
  for (const auto& c : cases) {
    const CliResult r = scoutsim(base + c.args);
    EXPECT_EQ(r.code, 2) << c.args << "\n" << r.out;
    EXPECT_TRUE(has(r, c.message)) << c.args << "\n" << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
    EXPECT_FALSE(fs::exists(dir)) << c.args;
  }
}

}  // namespace
}  // namespace scout
