#include "app/view_command.h"

#include <iostream>

#include "app/usage.h"
#include "engine/error.h"
#include "render/view_page.h"

namespace scout {

namespace {

int usage_error(const std::string& message) {
  std::cerr << "scoutsim: " << message << "\nRun 'scoutsim view --help' for usage.\n";
  return 2;
}

void say_written(const std::string& path) {
  std::cout << "view: " << path << " (open it in a browser; it needs no network)\n";
}

}  // namespace

int cmd_view(const std::vector<std::string>& args) {
  std::string dir;
  bool quiet = false;
  for (const std::string& a : args) {
    if (a == "--help" || a == "-h") {
      std::cout << usage::kViewUsage;
      return 0;
    }
    if (a == "--quiet" || a == "-q") {
      quiet = true;
    } else if (!a.empty() && a[0] == '-') {
      return usage_error("unknown option '" + a + "' of view");
    } else if (dir.empty()) {
      dir = a;
    } else {
      return usage_error("view takes one folder (got '" + dir + "' and '" + a + "')");
    }
  }
  if (dir.empty()) {
    return usage_error("view needs a run's output folder, e.g. out/bound_open_loop");
  }
  const std::string path = render::write_view(dir);
  if (!quiet) say_written(path);
  return 0;
}

void write_view_after_run(const std::string& dir, bool quiet) {
  const std::string path = render::write_view(dir);
  if (!quiet) say_written(path);
}

}  // namespace scout
