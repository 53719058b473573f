// The local pool of a sweep or a tune: each run is a child process of this same
// binary (`scoutsim run ... --quiet --out DIR/runs/NNNN`), up to `jobs` at once, so a
// run that crashes, diverges or errors ends only itself. After each run its folder
// gets sweep_run.json (exit code and stderr), last and atomically.
#pragma once

#include <atomic>
#include <functional>
#include <string>
#include <vector>

namespace scout {

struct PoolJob {
  std::string id;                 // "0007"
  std::string dir;                // the run's folder (created by the run)
  std::vector<std::string> args;  // after the program: {"run", SCENARIO, ...}
};

struct PoolOptions {
  int jobs = 1;  // children at once
  // Called in the parent as each run ends (after sweep_run.json is written).
  std::function<void(const PoolJob&, int exit_code)> on_done;
  // Called about every 0.2 s while runs are under way (progress lines).
  std::function<void()> on_wait;
  // When it becomes true the running children are sent SIGTERM (SIGKILL after 0.8 s),
  // no new one starts, and run_pool returns false. Their folders get no
  // sweep_run.json: a resumed sweep runs them again.
  const std::atomic<bool>* stop_requested = nullptr;
};

// This binary's absolute path (/proc/self/exe resolved).
std::string self_exe();

// The number of cores this process may use (at least 1).
int available_cores();

// Runs every job; true when all ran, false when stopped. Throws Error when a child
// cannot be started at all (fork fails).
bool run_pool(const std::vector<PoolJob>& jobs, const PoolOptions& options);

// Starts `argv` with stdout to a pipe; returns the pid and sets `stdout_fd`. Stderr
// is inherited. Throws Error when it cannot start.
int spawn_with_stdout_pipe(const std::vector<std::string>& argv, int& stdout_fd);

// An exit status from waitpid as a number: the exit code, or 128 + N for signal N
// (as a shell, and the Dask runner, write it).
int exit_code_of(int wait_status);

}  // namespace scout
