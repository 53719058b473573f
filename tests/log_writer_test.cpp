// log.csv's number format and its rows: the fast formatter against a plain reference,
// and rows written through the buffer read back as they were logged.
#include "engine/log_writer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "bindings/model_loader.h"
#include "test_util.h"

namespace scout {
namespace {

std::string formatted(double v) {
  char buf[LogWriter::kMaxValueChars + 8];
  char* end = LogWriter::put(buf, v);
  EXPECT_LE(static_cast<size_t>(end - buf), LogWriter::kMaxValueChars);
  EXPECT_EQ(end[-1], ',');
  return std::string(buf, end - 1);
}

// The format as documented, written the slow, obvious way.
std::string reference(double v) {
  char buf[64];
  if (!std::isfinite(v) || std::abs(v) >= 1e12) {
    std::snprintf(buf, sizeof buf, "%.8g", v);
    std::string s = buf;
    return s;  // to_chars' general format and %g agree here ("1e+12", "nan", "-inf")
  }
  const long long micro = std::llround(std::abs(v) * 1e6);
  std::snprintf(buf, sizeof buf, "%s%lld.%06lld", v < 0 && micro ? "-" : "", micro / 1000000,
                micro % 1000000);
  std::string s = buf;
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  return s;
}

TEST(LogWriter, NumbersAreWrittenAsTheDocumentedFormatSays) {
  EXPECT_EQ(formatted(0), "0");
  EXPECT_EQ(formatted(-0.0), "0");
  EXPECT_EQ(formatted(-4e-7), "0");  // rounds to zero: no sign
  EXPECT_EQ(formatted(5e-7), "0.000001");
  EXPECT_EQ(formatted(-1.5), "-1.5");
  EXPECT_EQ(formatted(175.25), "175.25");
  EXPECT_EQ(formatted(10), "10");
  EXPECT_EQ(formatted(99.9999996), "100");
  EXPECT_EQ(formatted(-1e9), "-1000000000");
  EXPECT_EQ(formatted(0.1), "0.1");
  EXPECT_EQ(formatted(1e12), "1e+12");
  EXPECT_EQ(formatted(NAN), "nan");
  EXPECT_EQ(formatted(-INFINITY), "-inf");
}

TEST(LogWriter, TheFastFormatterAgreesWithTheReferenceOnAMillionValues) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> mantissa(-1, 1);
  std::uniform_int_distribution<int> exponent(-9, 13);
  int mismatches = 0;
  for (int i = 0; i < 1'000'000; ++i) {
    double v = mantissa(rng) * std::pow(10.0, exponent(rng));
    if (i % 4 == 0) v = std::round(v * 1e6) / 1e6 + (i % 8 == 0 ? 5e-7 : 0);  // ties, exact values
    if (formatted(v) != reference(v) && ++mismatches < 5)
      ADD_FAILURE() << "v = " << v << ": " << formatted(v) << " vs " << reference(v);
  }
  EXPECT_EQ(mismatches, 0);
}

TEST(LogWriter, RowsWrittenThroughTheBufferReadBackAsLogged) {
  const Model model = load_model("models/scout2_planar.lua", "models/scout2_planar.lua");
  const std::string dir = test::temp_dir("log_writer_rows");
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/log.csv";
  const int rows = 5000;  // several buffer drains
  {
    LogWriter log(path, model);
    State s;
    s.legs.resize(model.legs.size());
    Command cmd;
    cmd.channels = {{"b_value", 0}, {"a_value", 0}};
    for (int k = 0; k < rows; ++k) {
      s.t_s = k * 1e-3;
      s.body.pos_m.x() = -0.123456 * k;
      cmd.channels[0].second = k;
      cmd.channels[1].second = 0.5 * k;
      log.write(s, cmd);
    }
    log.finish();
  }
  std::ifstream in(path);
  std::string header, line;
  std::getline(in, header);
  EXPECT_NE(header.find(",ctl_a_value,ctl_b_value"), std::string::npos) << header;
  int n = 0;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string t, x;
    std::getline(row, t, ',');
    std::getline(row, x, ',');
    ASSERT_NEAR(std::stod(t), n * 1e-3, 5e-7) << line;
    ASSERT_EQ(x, reference(-0.123456 * n)) << line;
    const std::string tail = line.substr(line.rfind(',', line.rfind(',') - 1) + 1);
    ASSERT_EQ(tail, reference(0.5 * n) + "," + reference(n)) << line;
    ++n;
  }
  EXPECT_EQ(n, rows);
}

}  // namespace
}  // namespace scout
