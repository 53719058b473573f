// A seeded mutation test of the loaders and the controller boundary: every model and
// example file, changed at random (a number made huge, negative, NaN or a word, a line
// dropped, the file cut short, stray characters), must load, or fail with a scoutsim
// Error that says what is wrong; what loads must run a few ticks and end cleanly
// (a run's own failures are reported in its summary). Never a crash, a hang or a
// stray exception. The seed is fixed: the same mutants every run.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <random>

#include "tests/test_util.h"

namespace scout {
namespace {

namespace fs = std::filesystem;

// A copy of the repository's `dir` under `root` (the mutants are written beside the
// copies, so that base() and relative paths still resolve); its .lua files, sorted.
std::vector<std::string> copy_of(const std::string& dir, const std::string& root) {
  fs::create_directories(root + "/" + dir);
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(std::string(SCOUT_SOURCE_DIR) + "/" + dir)) {
    if (e.path().extension() != ".lua") continue;
    const std::string to = root + "/" + dir + "/" + e.path().filename().string();
    fs::copy_file(e.path(), to, fs::copy_options::overwrite_existing);
    out.push_back(to);
  }
  std::sort(out.begin(), out.end());
  return out;
}

// One random change of `text`.
std::string mutate(const std::string& text, std::mt19937& rng) {
  std::string s = text;
  auto pick = [&](size_t n) { return std::uniform_int_distribution<size_t>(0, n - 1)(rng); };
  switch (pick(6)) {
    case 0: {  // a number becomes something else
      std::vector<size_t> at;
      for (size_t i = 0; i < s.size(); ++i)
        if (std::isdigit(static_cast<unsigned char>(s[i])) && (i == 0 || !std::isalnum(s[i - 1])))
          at.push_back(i);
      if (at.empty()) return s;
      const size_t i = at[pick(at.size())];
      size_t j = i;
      while (j < s.size() && (std::isdigit(static_cast<unsigned char>(s[j])) || s[j] == '.')) ++j;
      const char* with[] = {"-1", "0", "1e308", "(0/0)", "\"word\"", "true", "-1e-9", "1e9"};
      return s.substr(0, i) + with[pick(8)] + s.substr(j);
    }
    case 1: {  // a line is dropped
      const size_t a = s.find('\n', pick(s.size()));
      const size_t b = a == std::string::npos ? a : s.find('\n', a + 1);
      return a == std::string::npos || b == std::string::npos ? s : s.erase(a, b - a);
    }
    case 2:  // the file is cut short
      return s.substr(0, pick(s.size()));
    case 3: {  // stray characters
      const char* junk[] = {",", "}", "{", "\"", "=", "nil", "..", "\n"};
      return s.insert(pick(s.size()), junk[pick(8)]);
    }
    case 4: {  // a string value becomes a number
      const size_t q = s.find('"', pick(s.size()));
      const size_t e = q == std::string::npos ? q : s.find('"', q + 1);
      return q == std::string::npos || e == std::string::npos ? s : s.replace(q, e - q + 1, "42");
    }
    default: {  // a field name is misspelt
      const size_t u = s.find('_', pick(s.size()));
      return u == std::string::npos ? s : s.replace(u, 1, "x");
    }
  }
}

struct Outcome {
  int loaded = 0, refused = 0, ran = 0;
};

// Loads a mutant scenario (and its model), runs what loads for 20 ms. Anything thrown
// that is not a scoutsim Error fails the test.
void try_scenario(const std::string& path, const std::string& out_dir, Outcome& o) {
  try {
    Scenario sc = load_scenario(path);
    sc.duration_s = 0.02;
    ++o.loaded;
    const Summary s = test::run(sc, out_dir);
    ++o.ran;
    EXPECT_NEAR(s.sim_time_s, s.error.empty() ? 0.02 : s.sim_time_s, 1e-9) << path;
  } catch (const Error& e) {
    ++o.refused;
    EXPECT_FALSE(std::string(e.what()).empty()) << path;
  }
}

TEST(LoaderMutation, ExamplesAndModelsChangedAtRandomLoadOrSayWhy) {
  std::mt19937 rng(20261215);
  const std::string dir = test::temp_dir("mutants");
  fs::create_directories(dir);
  Outcome scenarios, models;
  int n = 0;
  for (const std::string& file : copy_of("examples", dir)) {
    const std::string text = test::read_file(file);
    for (int k = 0; k < 30; ++k) {
      const std::string mutant =
          fs::path(file).parent_path().string() + "/.mutant_" + std::to_string(n++) + ".lua";
      test::write_file(mutant, mutate(mutate(text, rng), rng));
      try_scenario(mutant, dir + "/run", scenarios);
      fs::remove(mutant);
    }
  }
  for (const std::string& file : copy_of("models", dir)) {
    const std::string text = test::read_file(file);
    for (int k = 0; k < 60; ++k) {
      const std::string mutant =
          fs::path(file).parent_path().string() + "/.mutant_" + std::to_string(n++) + ".lua";
      test::write_file(mutant, mutate(text, rng));
      try {
        load_model(mutant, mutant);
        ++models.loaded;
      } catch (const Error& e) {
        ++models.refused;
        EXPECT_NE(std::string(e.what()).find(".mutant_"), std::string::npos)
            << "the error names the file: " << e.what();
      }
      fs::remove(mutant);
    }
  }
  std::printf("mutants: scenarios %d refused, %d ran; models %d refused, %d loaded\n",
              scenarios.refused, scenarios.ran, models.refused, models.loaded);
  // Both kinds of outcome occur: the mutations reach the loaders' checks and past them.
  EXPECT_GT(scenarios.refused, 20);
  EXPECT_GT(scenarios.ran, 20);
  EXPECT_GT(models.refused, 10);
  EXPECT_GT(models.loaded, 5);
}

}  // namespace
}  // namespace scout
