// Starting other programs (ffmpeg, python3) without a shell: arguments are passed
// as they are, so paths with spaces or quotes need no escaping.
#pragma once

#include <atomic>
#include <string>
#include <vector>

namespace scout::render {

// Full path of an executable `name` found on PATH, or "" when there is none.
std::string find_program(const std::string& name);

// Runs argv[0] (a path) with the arguments and waits. Returns its exit status, or
// -1 when it could not be started or was killed by a signal. When `stop` turns true
// while it runs, the program is sent SIGTERM (then SIGKILL after 0.5 s) and
// kProgramStopped is returned.
constexpr int kProgramStopped = -2;
int run_program(const std::vector<std::string>& argv, const std::atomic<bool>* stop = nullptr);

}  // namespace scout::render
