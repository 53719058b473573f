// The replay page in a real browser: headless Chromium (Debian's) opens view.html from
// the file system, seeks or plays to a time given in the address, and takes a
// screenshot; the test finds the robot's body and the plots' cursor by their colours
// (render/view/data.js: body #4682b4, cursor #e000e0). Skipped, saying so, where
// Chromium is not installed; tools/install-deps.sh installs it, so CI runs it.
#include <gtest/gtest.h>

#include <cmath>

#include "render/image.h"
#include "render/png_io.h"
#include "render/program.h"
#include "tests/test_util.h"

namespace scout::render {
namespace {

constexpr int kWidth = 1000, kHeight = 1100;  // px, the browser window (device pixel ratio 1)
constexpr int kPlotLeft = 76, kPlotMargins = kPlotLeft + 14;  // px, round the plots (plots.js)
constexpr double kSceneShare = 0.36;  // of the window's height, the scene (view.html)

bool same(Rgb8 a, Rgb8 b) { return a.r == b.r && a.g == b.g && a.b == b.b; }
const Rgb8 kBody{70, 130, 180}, kCursor{224, 0, 224};
constexpr const char* kNoBrowser =
    "chromium is not installed, so the view page is not tried in a browser here "
    "(tools/install-deps.sh installs it)";

std::string chromium() {
  for (const char* name : {"chromium", "chromium-browser"})
    if (const std::string path = find_program(name); !path.empty()) return path;
  return "";
}

// Screenshots of `page` at each address hash, two browsers at a time.
std::vector<Image> screenshots(const std::string& page, const std::vector<std::string>& hashes) {
  const std::string browser = chromium();
  const std::string dir = std::filesystem::path(page).parent_path().string();
  std::string command;
  for (size_t k = 0; k < hashes.size(); ++k) {
    const std::string n = std::to_string(k);
    command += "timeout 120 " + browser +
               " --headless --disable-gpu --no-sandbox --no-first-run --hide-scrollbars"
               " --user-data-dir=" +
               dir + "/profile" + n + " --window-size=" + std::to_string(kWidth) + "," +
               std::to_string(kHeight) + " --virtual-time-budget=4000 --screenshot=" + dir +
               "/shot" + n + ".png 'file://" + page + "#" + hashes[k] + "' >" + dir + "/browser" +
               n + ".txt 2>&1 &\n";
  }
  test::shell(command + "wait");
  std::vector<Image> shots;
  for (size_t k = 0; k < hashes.size(); ++k) {
    const std::string png = dir + "/shot" + std::to_string(k) + ".png";
    EXPECT_TRUE(std::filesystem::exists(png))
        << hashes[k] << ": no screenshot; the browser said:\n"
        << test::read_file(dir + "/browser" + std::to_string(k) + ".txt");
    shots.push_back(std::filesystem::exists(png) ? read_png(png) : Image{});
  }
  return shots;
}

struct Found {
  long pixels = 0;
  double mean_x = NAN;  // px
};

Found find_in_column(const Image& img, int x, Rgb8 colour) {
  Found f;
  for (int y = 0; y < img.height; ++y) f.pixels += same(img.at(x, y), colour);
  f.mean_x = x;
  return f;
}

// The pixels of exactly `colour` in rows [y0, y1).
Found find(const Image& img, Rgb8 colour, int y0, int y1) {
  Found f;
  double sum_x = 0;
  for (int y = std::max(0, y0); y < std::min(img.height, y1); ++y)
    for (int x = 0; x < img.width; ++x)
      if (same(img.at(x, y), colour)) {
        ++f.pixels;
        sum_x += x;
      }
  if (f.pixels) f.mean_x = sum_x / f.pixels;
  return f;
}

// The cursor: the columns below the scene holding a tall run of its colour (the legend's
// small key of the same colour is left out). Mean column, NAN when there is none.
double cursor_x(const Image& img) {
  double sum_x = 0;
  int columns = 0;
  for (int x = 0; x < img.width; ++x) {
    const Found in_column = find_in_column(img, x, kCursor);
    if (in_column.pixels >= 60) {
      sum_x += x;
      ++columns;
    }
  }
  return columns ? sum_x / columns : NAN;
}

std::string page_of(const std::string& scenario, double duration_s, const std::string& name) {
  const std::string dir = std::filesystem::absolute(test::temp_dir(name)).string();
  const test::CliResult r = test::scoutsim("run " + scenario + " --quiet --view --duration " +
                                           std::to_string(duration_s) + " --out " + dir);
  EXPECT_EQ(r.code, 0) << r.out;
  return dir + "/view.html";
}

const int kSceneBottom = static_cast<int>(kSceneShare * kHeight) + 30;  // px, with the header

TEST(ViewBrowser, TheRobotIsDrawnAndTheCursorFollowsThePlayback) {
  if (chromium().empty()) GTEST_SKIP() << kNoBrowser;
  const std::string page = page_of("examples/bound_open_loop.lua", 2, "view_browser_bound");
  // One seeks to 0.5 s; the other starts there and plays at 2x until 1.5 s.
  const std::vector<Image> shots =
      screenshots(page, {"t=0.5&play=0", "t=0.5&play=1&speed=2&until=1.5"});
  ASSERT_EQ(shots.size(), 2u);
  for (const Image& img : shots) {
    ASSERT_EQ(img.width, kWidth);
    // The body, in the side view that follows it: centred, and of the size of a 0.6 m body
    // drawn some 270 px/m (at least a few thousand pixels).
    const Found body = find(img, kBody, 0, kSceneBottom);
    EXPECT_GT(body.pixels, 3000);
    EXPECT_NEAR(body.mean_x, kWidth / 2.0, 60);
    EXPECT_EQ(find(img, kBody, kSceneBottom, kHeight).pixels, 0) << "the body outside the scene";
  }
  const double at_start = cursor_x(shots[0]), after_play = cursor_x(shots[1]);
  ASSERT_FALSE(std::isnan(at_start)) << "no cursor in the plots";
  ASSERT_FALSE(std::isnan(after_play)) << "no cursor in the plots";
  // The plots span the run (2 s) over the window less their margins: 1 s of playback
  // moves the cursor by half that width.
  const double expected_px = (kWidth - kPlotMargins) / 2.0;
  EXPECT_NEAR(after_play - at_start, expected_px, 0.02 * expected_px);
  // And at 0.5 s of 2 s, a quarter of the way along.
  EXPECT_NEAR(at_start, kPlotLeft + 0.25 * (kWidth - kPlotMargins), 0.02 * expected_px);
}

TEST(ViewBrowser, TheThreeDModelIsDrawnInThreeDAndThePlotsNarrowToAWindow) {
  if (chromium().empty()) GTEST_SKIP() << kNoBrowser;
  const std::string page = page_of("examples/bound_3d.lua", 1, "view_browser_3d");
  // The second also narrows the plots to 0.2 s around the cursor.
  const std::vector<Image> shots =
      screenshots(page, {"t=0.8&play=0", "t=0.3&play=0&view=side&window=0.2"});
  ASSERT_EQ(shots.size(), 2u);
  // 3D: the lit faces are shades of the body's blue; the side view has it exact.
  long bluish = 0;
  for (int y = 0; y < kSceneBottom; ++y)
    for (int x = 0; x < shots[0].width; ++x) {
      const Rgb8 c = shots[0].at(x, y);
      bluish += c.b > c.r + 50 && c.r < 130 && c.b > 100 && c.g < c.b - 20;
    }
  EXPECT_GT(bluish, 3000);
  EXPECT_EQ(find(shots[0], kBody, 0, kSceneBottom).pixels < bluish, true);
  EXPECT_GT(find(shots[1], kBody, 0, kSceneBottom).pixels, 3000);
  // 0.8 s of 1 s along the whole run; in the middle of the window from 0.2 to 0.4 s.
  const double plot_px = kWidth - kPlotMargins;
  EXPECT_NEAR(cursor_x(shots[0]), kPlotLeft + 0.8 * plot_px, 0.02 * plot_px);
  EXPECT_NEAR(cursor_x(shots[1]), kPlotLeft + 0.5 * plot_px, 0.01 * plot_px);
}

}  // namespace
}  // namespace scout::render
