// Reading log.csv back for the replay page: the columns asked for, and a cut or
// damaged file refused with its name and line.
#include "render/log_table.h"

#include <gtest/gtest.h>

#include "engine/error.h"
#include "tests/test_util.h"

namespace scout::render {
namespace {

std::string write_log(const std::string& name, const std::string& text) {
  const std::string dir = test::temp_dir("log_table_" + name);
  std::filesystem::create_directories(dir);
  test::write_file(dir + "/log.csv", text);
  return dir + "/log.csv";
}

std::string error_of(const std::string& path, const std::vector<std::string>& wanted) {
  try {
    read_log_table(path, wanted);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(LogTable, ReadsTheColumnsAskedForInTheirOrder) {
  const std::string path = write_log("ok", "t,x,front_phase,z\n0,1.5,0,0.3\n0.001,-2,2,nan\n");
  const LogTable t = read_log_table(path, {"z", "t", "front_phase", "no_such"});
  ASSERT_EQ(t.names, (std::vector<std::string>{"z", "t", "front_phase"}));
  EXPECT_EQ(t.rows(), 2u);
  EXPECT_EQ(t.column("no_such"), -1);
  EXPECT_DOUBLE_EQ(t.columns[t.column("t")][1], 0.001);
  EXPECT_DOUBLE_EQ(t.columns[t.column("front_phase")][1], 2);
  EXPECT_DOUBLE_EQ(t.columns[t.column("z")][0], 0.3);
  EXPECT_TRUE(std::isnan(t.columns[t.column("z")][1]));
}

TEST(LogTable, ACutLastRowIsRefusedNamingTheLine) {
  const std::string path = write_log("cut", "t,x,z\n0,1,2\n0.001,1,2\n0.002,1");
  const std::string e = error_of(path, {"t"});
  EXPECT_NE(e.find(path + ":4:"), std::string::npos) << e;
  EXPECT_NE(e.find("cut short"), std::string::npos) << e;
}

TEST(LogTable, ARowWithTooFewOrTooManyFieldsIsRefused) {
  const std::string few = write_log("few", "t,x,z\n0,1,2\n0.001,1\n");
  EXPECT_NE(error_of(few, {"t"}).find(few + ":3: 2 fields where the header has 3"),
            std::string::npos)
      << error_of(few, {"t"});
  const std::string many = write_log("many", "t,x,z\n0,1,2,4\n");
  EXPECT_NE(error_of(many, {"z"}).find(many + ":2: 4 fields"), std::string::npos);
}

TEST(LogTable, AFieldThatIsNotANumberIsNamedWithItsColumn) {
  const std::string path = write_log("word", "t,x,z\n0,1,2\n0.001,abc,2\n");
  const std::string e = error_of(path, {"x"});
  EXPECT_NE(e.find(path + ":3: column x holds 'abc', not a number"), std::string::npos) << e;
  // A column not asked for is not parsed, but the row is still counted.
  EXPECT_EQ(error_of(path, {"t"}), "");
}

TEST(LogTable, AnEmptyOrMissingFileIsNamed) {
  const std::string empty = write_log("empty", "");
  EXPECT_NE(error_of(empty, {"t"}).find(empty + ": empty"), std::string::npos);
  EXPECT_NE(error_of("/nonexistent/log.csv", {"t"}).find("/nonexistent/log.csv: cannot read"),
            std::string::npos);
}

}  // namespace
}  // namespace scout::render
