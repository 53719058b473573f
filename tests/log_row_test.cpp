// The log in memory (engine/log_row.h) against the log.csv the same run writes: the
// same header, the same number of rows, every value equal at log.csv's precision.
#include "engine/log_row.h"

#include <gtest/gtest.h>

#include "tests/test_util.h"

namespace scout {
namespace {

// log.csv prints six decimals below 1e12 (engine/log_writer.cpp), 8 significant
// digits above.
bool equal_as_printed(double memory, double printed) {
  if (std::isnan(memory) || std::isnan(printed)) return std::isnan(memory) && std::isnan(printed);
  if (std::abs(memory) >= 1e12) return std::abs(memory - printed) <= 1e-7 * std::abs(memory);
  return std::abs(memory - printed) <= 5e-7 + 1e-12 * std::abs(memory);
}

struct MemoryLog {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
};

MemoryLog run_keeping_log(Scenario sc, const std::string& dir) {
  const Model model = load_model(sc.model_path, sc.model_path);
  auto controller =
      make_lua_controller(sc.controller_path, sc.params, static_cast<long long>(sc.seed));
  MemoryLog m;
  std::vector<std::string> channels;
  const LogColumns groups = log_columns_for(sc);
  RunOptions opt;
  opt.out_dir = dir;
  opt.on_log = [&](const State& s, const Command& cmd) {
    if (m.columns.empty()) {
      channels = log_channels(cmd);
      m.columns = log_columns(model, groups, channels);
    }
    m.rows.emplace_back();
    append_log_row(s, model, groups, cmd, channels, m.rows.back());
  };
  const Summary summary = run_scenario(sc, model, *controller, opt);
  EXPECT_EQ(summary.error, "");
  return m;
}

void expect_equal_to_log_csv(bool log_all) {
  Scenario sc = load_scenario("examples/bound_closed_loop_slip.lua");
  sc.duration_s = 0.6;  // touchdowns, stances and slip bounds, controller channels
  sc.log_all = log_all;
  const std::string dir = test::temp_dir(log_all ? "log_row_all" : "log_row");
  const MemoryLog m = run_keeping_log(sc, dir);
  const test::Csv csv = test::read_csv(dir + "/log.csv");
  ASSERT_EQ(m.columns, csv.header);
  ASSERT_EQ(m.rows.size(), csv.rows.size());
  ASSERT_GT(m.rows.size(), 100u);
  int mismatches = 0;
  for (size_t r = 0; r < m.rows.size(); ++r) {
    ASSERT_EQ(m.rows[r].size(), csv.header.size()) << "row " << r;
    for (size_t c = 0; c < csv.header.size(); ++c)
      if (!equal_as_printed(m.rows[r][c], csv.rows[r][c]) && ++mismatches < 5)
        ADD_FAILURE() << "row " << r << " column " << csv.header[c] << ": " << m.rows[r][c]
                      << " in memory, " << csv.rows[r][c] << " in log.csv";
  }
  EXPECT_EQ(mismatches, 0);
}

TEST(LogRow, EqualsLogCsvAtItsPrecision) { expect_equal_to_log_csv(false); }

TEST(LogRow, EqualsLogCsvWithEveryColumnToo) { expect_equal_to_log_csv(true); }

// The whole-number columns (the Python module hands them over as integers): log.csv
// prints them without decimals in every row, and they are the phases and flags.
TEST(LogRow, WholeColumnsArePhasesAndFlagsThatLogCsvPrintsAsIntegers) {
  for (const bool log_all : {false, true}) {
    Scenario sc = load_scenario("examples/bound_closed_loop_slip.lua");
    sc.duration_s = 0.3;
    sc.log_all = log_all;
    const std::string dir = test::temp_dir("log_row_whole");
    const Model model = load_model(sc.model_path, sc.model_path);
    auto controller =
        make_lua_controller(sc.controller_path, sc.params, static_cast<long long>(sc.seed));
    std::vector<bool> whole;
    RunOptions opt;
    opt.out_dir = dir;
    opt.on_log = [&](const State& s, const Command& cmd) {
      if (whole.empty())
        whole = log_whole_columns(s, model, log_columns_for(sc), log_channels(cmd).size());
    };
    run_scenario(sc, model, *controller, opt);
    std::stringstream text(test::read_file(dir + "/log.csv"));
    std::string line;
    std::getline(text, line);
    std::vector<std::string> header;
    std::stringstream hs(line);
    for (std::string c; std::getline(hs, c, ',');) header.push_back(c);
    ASSERT_EQ(whole.size(), header.size());
    for (int r = 0; std::getline(text, line); ++r) {
      std::stringstream row(line);
      size_t c = 0;
      for (std::string cell; std::getline(row, cell, ','); ++c) {
        if (whole[c]) {
          ASSERT_EQ(cell.find_first_of(".en"), std::string::npos)
              << "row " << r << " " << header[c] << ": " << cell;
        }
      }
    }
    std::vector<std::string> named;
    for (size_t c = 0; c < header.size(); ++c)
      if (whole[c]) named.push_back(header[c]);
    for (const char* want : {"body_contact", "front_phase", "front_stance", "back_toe_contact"})
      EXPECT_NE(std::find(named.begin(), named.end(), want), named.end()) << want;
    for (const char* measured : {"t", "x", "pitch_deg", "front_cmd_nm", "front_len_m"})
      EXPECT_EQ(std::find(named.begin(), named.end(), measured), named.end()) << measured;
  }
}

TEST(LogRow, ChannelsAreSortedAndAMissingOneIsNaN) {
  Command first;
  first.channels = {{"b", 1}, {"a", 2}};
  const std::vector<std::string> channels = log_channels(first);
  EXPECT_EQ(channels, (std::vector<std::string>{"a", "b"}));
  Command later;
  later.channels = {{"b", 3}};
  const Model model = load_model("models/scout2_planar.lua", "models/scout2_planar.lua");
  State s;
  s.legs.resize(model.legs.size());
  std::vector<double> row;
  append_log_row(s, model, LogColumns{}, later, channels, row);
  ASSERT_GE(row.size(), 2u);
  EXPECT_TRUE(std::isnan(row[row.size() - 2]));
  EXPECT_EQ(row.back(), 3);
}

}  // namespace
}  // namespace scout
