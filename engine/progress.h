// The one-line progress bar a long run shows on a terminal: how far the simulated
// time has come, and when the run should end at its pace so far.
#pragma once

#include <string>

namespace scout {

// "[#########-----------]  45 %  t = 4.50 / 10.00 s  ETA 3.1 s": a bar of
// `bar_chars` characters; the ETA is the wall time left at the pace so far.
std::string progress_line(double t_s, double duration_s, double wall_s, int bar_chars = 20);

}  // namespace scout
