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

}  // namespace
}  // namespace scout::render
