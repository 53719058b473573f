// libOSMesa is opened only when a frame is drawn: a run without frames (every sweep
// child, every test) starts without loading it and the LLVM behind it.
#include "render/gl_library.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "render/gl_renderer.h"
#include "tests/test_util.h"

namespace scout::render {
namespace {

bool osmesa_mapped() {
  return test::read_file("/proc/self/maps").find("libOSMesa") != std::string::npos;
}

// One test, so the order holds however the binary is run.
TEST(GlLibrary, OpenedByTheFirstRendererAndNotBefore) {
  EXPECT_FALSE(osmesa_mapped()) << "the test binary links libOSMesa";
  EXPECT_FALSE(gl_library_opened());
  GlRenderer renderer(16, 12);
  EXPECT_TRUE(gl_library_opened());
  EXPECT_TRUE(osmesa_mapped());
  EXPECT_EQ(&gl_library(), &gl_library()) << "opened once";
  EXPECT_NE(gl_library().Viewport, nullptr);
  EXPECT_NE(gl_library().OSMesaCreateContextExt, nullptr);
}

// The dynamic loader's own account of what `scoutsim run` opens.
std::string libraries_opened_by(const std::string& args) {
  const std::string dir = test::temp_dir("gl_library");
  std::filesystem::create_directories(dir);
  const std::string trace = dir + "/ld.txt";
  const std::string cmd = std::string("LD_DEBUG=libs LD_DEBUG_OUTPUT=") + trace + " " +
                          SCOUTSIM_BIN + " run examples/bound_open_loop.lua --duration 0.05 " +
                          "--quiet --out " + dir + "/run " + args + " >/dev/null 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::string text;
  for (const auto& f : std::filesystem::directory_iterator(dir))
    if (f.path().filename().string().rfind("ld.txt", 0) == 0) text += test::read_file(f.path());
  std::filesystem::remove_all(dir);
  return text;
}

TEST(GlLibrary, ARunWithoutFramesNeverOpensOSMesa) {
  const std::string plain = libraries_opened_by("");
  ASSERT_NE(plain.find("liblua5.4"), std::string::npos) << "no loader trace: " << plain;
  EXPECT_EQ(plain.find("libOSMesa"), std::string::npos);
  const std::string framed = libraries_opened_by("--frames " + test::temp_dir("gl_library_frames"));
  EXPECT_NE(framed.find("libOSMesa"), std::string::npos);
  std::filesystem::remove_all(test::temp_dir("gl_library_frames"));
}

// With libOSMesa unreadable (an empty file bound over it in a mount namespace of the
// test's own), --frames stops before the run with one line naming the library and the
// package. Skipped where mount namespaces are not allowed (not root).
TEST(GlLibrary, MissingOSMesaIsOneLineBeforeTheRun) {
  const std::string lib = "/usr/lib/x86_64-linux-gnu/libOSMesa.so.8";
  std::error_code ec;
  const std::string real = std::filesystem::canonical(lib, ec).string();
  if (ec) GTEST_SKIP() << lib << " is not there";
  const std::string dir = test::temp_dir("gl_library_missing");
  const test::CliResult r =
      test::shell("unshare --mount sh -c 'mount --bind /dev/null " + real + " || exit 77; " +
                  SCOUTSIM_BIN + " run examples/bound_open_loop.lua --duration 0.05 --frames " +
                  dir + "/frames --out " + dir + "/run'");
  if (r.code == 77 || test::has(r, "unshare:")) GTEST_SKIP() << "no mount namespace: " << r.out;
  EXPECT_EQ(r.code, 3) << r.out;
  EXPECT_TRUE(test::has(r, "scoutsim: error: frames need OSMesa, which could not be loaded ("))
      << r.out;
  EXPECT_TRUE(test::has(r, "install it with: apt-get install libosmesa6")) << r.out;
  EXPECT_FALSE(std::filesystem::exists(dir + "/run/log.csv"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace scout::render
