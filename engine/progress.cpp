#include "engine/progress.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace scout {

std::string progress_line(double t_s, double duration_s, double wall_s, int bar_chars) {
  const double done = duration_s > 0 ? std::clamp(t_s / duration_s, 0.0, 1.0) : 1.0;
  const int filled = static_cast<int>(std::floor(done * bar_chars));
  const std::string bar =
      "[" + std::string(filled, '#') + std::string(bar_chars - filled, '-') + "]";
  char eta[64] = "";
  if (done > 0 && done < 1) {
    const double left_s = wall_s * (1 - done) / done;
    if (left_s < 120)
      std::snprintf(eta, sizeof eta, "ETA %.1f s", left_s);
    else
      std::snprintf(eta, sizeof eta, "ETA %ld min %02ld s", std::lround(left_s) / 60,
                    std::lround(left_s) % 60);
  }
  char line[160];
  std::snprintf(line, sizeof line, "%s %3d %%  t = %.2f / %.2f s  %s", bar.c_str(),
                static_cast<int>(std::floor(100 * done)), t_s, duration_s, eta);
  return line;
}

}  // namespace scout
