// The replay page as a file: decimation that keeps short events, a page that loads
// nothing from elsewhere, and `scoutsim view` / `run --view` with their errors.
#include "render/view_page.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <unistd.h>

#include "engine/error.h"
#include "tests/test_util.h"

namespace scout::render {
namespace {

using test::has;
using test::scoutsim;

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

LogTable table(const std::vector<std::string>& names,
               const std::vector<std::vector<double>>& cols) {
  LogTable t;
  t.names = names;
  t.columns = cols;
  return t;
}

// A short real run of the planar bound, once per process.
const std::string& bound_dir() {
  static const std::string dir = [] {
    Scenario sc = load_scenario("examples/bound_open_loop.lua");
    sc.duration_s = 0.5;
    const std::string d = test::temp_dir("view_page_bound");
    test::run(sc, d);
    return d;
  }();
  return dir;
}

TEST(ViewPage, DecimationKeepsAOneTickFlagAndSamplesTheRest) {
  const LogTable in = table(
      {"t", "front_motor_clip", "front_true_slip", "front_phase"},
      {{0, 1, 2, 3, 4, 5, 6}, {0, 0, 0, 1, 0, 0, 0}, {0, 0, 0, 0, 0, 0, 1}, {0, 1, 1, 2, 2, 0, 0}});
  const LogTable out = decimate(in, 3);
  EXPECT_EQ(out.columns[0], (std::vector<double>{0, 3, 6}));
  EXPECT_EQ(out.columns[1], (std::vector<double>{0, 1, 0}));  // the clip at row 3
  EXPECT_EQ(out.columns[2], (std::vector<double>{0, 0, 1}));  // the last, alone
  EXPECT_EQ(out.columns[3], (std::vector<double>{0, 2, 0}));  // a phase is sampled
}

TEST(ViewPage, RowsEveryFiveMillisecondsAndNoMoreThanTheCap) {
  std::vector<double> t(60001);
  for (size_t i = 0; i < t.size(); ++i) t[i] = 0.001 * i;  // 60 s at 1 kHz
  const LogTable log = table({"t"}, {t});
  EXPECT_EQ(view_stride(log, {}), 5u);
  ViewOptions few;
  few.max_rows = 1000;
  const size_t stride = view_stride(log, few);
  EXPECT_LE(decimate(log, stride).rows(), 1000u);
  EXPECT_GT(decimate(log, stride - 1).rows(), 1000u);
}

TEST(ViewPage, NumbersRoundedToWhatThePageShows) {
  const LogTable t =
      table({"t", "pitch_deg", "x", "front_slip_clip"}, {{0.0015}, {-12.3456789}, {-0.00001}, {1}});
  EXPECT_EQ(view_data_json(t),
            "{\"rows\": 1, \"columns\": {\n\"t\": [0.0015],\n\"pitch_deg\": [-12.35],\n\"x\": "
            "[0],\n\"front_slip_clip\": [1]}}");
}

TEST(ViewPage, ThePageCarriesTheRunAndLoadsNothingFromElsewhere) {
  const std::string page = view_page(bound_dir());
  EXPECT_FALSE(contains(page, "SCOUTSIM_DATA")) << "the data marker was not filled";
  EXPECT_FALSE(contains(page, "SCOUTSIM_SCRIPT"));
  EXPECT_TRUE(contains(page, "id=\"run-json\">{\"rows\": 100,"));  // 0.5 s, every 5 ms
  EXPECT_TRUE(contains(page, "\"front_torque_nm\": ["));
  EXPECT_TRUE(contains(page, "\"name\": \"scout2_planar\""));
  EXPECT_TRUE(contains(page, "examples/bound_open_loop.lua"));  // from summary.json
  for (const char* external : {"http:", "https:", "//cdn", "<link", " src=", "import ", "fetch("})
    EXPECT_FALSE(contains(page, external)) << external;
}

TEST(ViewPage, TextInTheDataCannotCloseItsScriptElement) {
  const std::string dir = test::temp_dir("view_page_script");
  std::filesystem::create_directories(dir);
  std::filesystem::copy(bound_dir() + "/log.csv", dir + "/log.csv");
  std::filesystem::copy(bound_dir() + "/model.json", dir + "/model.json");
  test::write_file(dir + "/summary.json", "{\"scenario\": \"</script><b>x</b>\"}");
  const std::string page = view_page(dir);
  EXPECT_TRUE(contains(page, "<\\/script><b>x<\\/b>"));
  EXPECT_FALSE(contains(page, "</script><b>"));
}

TEST(ViewCli, WritesTheViewBesideTheRun) {
  const test::CliResult r = scoutsim("view " + bound_dir());
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(has(r, "view: " + bound_dir() + "/view.html")) << r.out;
  EXPECT_EQ(test::read_file(bound_dir() + "/view.html"), view_page(bound_dir()));
  EXPECT_FALSE(std::filesystem::exists(bound_dir() + "/view.html.partial"));
}

TEST(ViewCli, AFolderARunIsWritingToIsRefused) {
  const std::string dir = test::temp_dir("view_cli_locked");
  std::filesystem::create_directories(dir);
  std::filesystem::copy(bound_dir() + "/log.csv", dir + "/log.csv");
  std::filesystem::copy(bound_dir() + "/model.json", dir + "/model.json");
  const int fd = ::open((dir + "/.scoutsim.lock").c_str(), O_CREAT | O_RDWR, 0644);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);  // as a run holds it
  const test::CliResult r = scoutsim("view " + dir);
  ::close(fd);
  EXPECT_EQ(r.code, 3) << r.out;
  EXPECT_TRUE(has(r, "another scoutsim run is writing to " + dir)) << r.out;
  EXPECT_FALSE(std::filesystem::exists(dir + "/view.html"));
  EXPECT_EQ(scoutsim("view " + dir).code, 0) << "once the run is over";
}

TEST(ViewCli, RunWithViewWritesItAtTheEnd) {
  const std::string dir = test::temp_dir("view_cli_run");
  const test::CliResult r =
      scoutsim("run examples/hopper_drop.lua --duration 0.2 --view --quiet --out " + dir);
  EXPECT_EQ(r.code, 0) << r.out;
  const std::string page = test::read_file(dir + "/view.html");
  EXPECT_TRUE(contains(page, "\"leg_len_m\": [")) << "the hopper's one leg";
  EXPECT_EQ(scoutsim("check examples/hopper_drop.lua --view").code, 2);
}

TEST(ViewCli, BadFoldersAndLogsAreOneLineNamingTheFile) {
  const std::string empty = test::temp_dir("view_cli_empty");
  std::filesystem::create_directories(empty);
  const std::string cut = test::temp_dir("view_cli_cut");
  std::filesystem::create_directories(cut);
  std::filesystem::copy(bound_dir() + "/model.json", cut + "/model.json");
  const std::string log = test::read_file(bound_dir() + "/log.csv");
  test::write_file(cut + "/log.csv", log.substr(0, log.size() / 2));
  const std::string other = test::temp_dir("view_cli_other_model");  // legs the log lacks
  std::filesystem::create_directories(other);
  std::filesystem::copy(bound_dir() + "/log.csv", other + "/log.csv");
  test::write_file(other + "/model.json", "{\"legs\": [{\"name\": \"ghost\"}]}");
  const std::string no_model = test::temp_dir("view_cli_no_model");
  std::filesystem::create_directories(no_model);
  std::filesystem::copy(bound_dir() + "/log.csv", no_model + "/log.csv");
  const struct {
    std::string args, message;
  } cases[] = {
      {"view /nonexistent/run", "scoutsim: error: /nonexistent/run: no such folder\n"},
      {"view " + empty, empty + "/log.csv: not found"},
      {"view " + no_model, no_model + "/model.json: not found"},
      {"view " + cut, cut + "/log.csv:"},
      {"view " + other, other + "/log.csv: no column 'ghost_hip_deg'"},
  };
  for (const auto& c : cases) {
    const test::CliResult r = scoutsim(c.args);
    EXPECT_EQ(r.code, 3) << c.args << ": " << r.out;
    EXPECT_TRUE(has(r, c.message)) << c.args << ": " << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  }
  EXPECT_FALSE(std::filesystem::exists(cut + "/view.html"));
  EXPECT_EQ(scoutsim("view").code, 2);
  EXPECT_EQ(scoutsim("view a b").code, 2);
  EXPECT_EQ(scoutsim("view --what").code, 2);
  EXPECT_EQ(scoutsim("view --help").code, 0);
  EXPECT_TRUE(has(scoutsim("help view"), "usage: scoutsim view DIR"));
}

}  // namespace
}  // namespace scout::render
