#include "app/run_pool.h"

#include <fcntl.h>
#include <sched.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include "engine/error.h"
#include "engine/sweep_results.h"

namespace scout {

namespace {

using Clock = std::chrono::steady_clock;

std::vector<char*> c_argv(std::vector<std::string>& argv) {
  std::vector<char*> out;
  for (std::string& a : argv) out.push_back(a.data());
  out.push_back(nullptr);
  return out;
}

// In the child after fork: default signal handling, then exec. Never returns.
[[noreturn]] void exec_child(std::vector<std::string> argv) {
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  sigset_t none;
  sigemptyset(&none);
  sigprocmask(SIG_SETMASK, &none, nullptr);
  std::vector<char*> args = c_argv(argv);
  execv(args[0], args.data());
  const std::string msg = "scoutsim: cannot start " + argv[0] + ": " + std::strerror(errno) + "\n";
  (void)!write(STDERR_FILENO, msg.data(), msg.size());
  _exit(127);
}

// Starts one run with stdout to /dev/null and stderr to `stderr_path`.
pid_t start_run(const std::string& exe, const PoolJob& job, const std::string& stderr_path) {
  std::vector<std::string> argv = {exe};
  argv.insert(argv.end(), job.args.begin(), job.args.end());
  const int err = ::open(stderr_path.c_str(), O_CREAT | O_TRUNC | O_WRONLY | O_CLOEXEC, 0644);
  if (err < 0) throw OutputError("cannot write " + stderr_path + ": " + std::strerror(errno));
  const pid_t pid = fork();
  if (pid == 0) {
    const int null = ::open("/dev/null", O_RDWR);
    dup2(null, STDIN_FILENO);
    dup2(null, STDOUT_FILENO);
    dup2(err, STDERR_FILENO);
    exec_child(argv);
  }
  ::close(err);
  if (pid < 0) throw Error(std::string("cannot start a run: ") + std::strerror(errno));
  return pid;
}

std::string read_and_remove(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  in.close();
  std::remove(path.c_str());
  return ss.str();
}

// Ends the running children: SIGTERM (they write their outputs as they are), then
// SIGKILL for any still there after 0.8 s.
void end_children(std::map<pid_t, size_t>& running, const std::vector<std::string>& stderr_files) {
  for (const auto& [pid, i] : running) kill(pid, SIGTERM);
  const auto deadline = Clock::now() + std::chrono::milliseconds(800);
  while (!running.empty()) {
    int status = 0;
    const pid_t pid = waitpid(-1, &status, WNOHANG);
    if (pid > 0) {
      std::remove(stderr_files[running[pid]].c_str());
      running.erase(pid);
      continue;
    }
    if (pid < 0 && errno == ECHILD) break;
    if (Clock::now() > deadline)
      for (const auto& [p, i] : running) kill(p, SIGKILL);
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

}  // namespace

std::string self_exe() {
  std::error_code ec;
  const std::filesystem::path p = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) throw Error("cannot find this program's path (/proc/self/exe): " + ec.message());
  return p.string();
}

int available_cores() {
  cpu_set_t set;
  if (sched_getaffinity(0, sizeof set, &set) == 0) return std::max(1, CPU_COUNT(&set));
  return std::max(1u, std::thread::hardware_concurrency());
}

int exit_code_of(int status) {
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return -1;
}

// SIGCHLD blocked while it lives, so that the pool sleeps until a child ends (or a
// stop signal's handler runs) instead of polling.
struct ChildSignalBlocked {
  ChildSignalBlocked() {
    sigset_t chld;
    sigemptyset(&chld);
    sigaddset(&chld, SIGCHLD);
    sigprocmask(SIG_BLOCK, &chld, &previous);
  }
  ~ChildSignalBlocked() { sigprocmask(SIG_SETMASK, &previous, nullptr); }
  // Waits up to `ms` for a child to end; a stop signal cuts it short (EINTR).
  static void wait_for_child(long ms) {
    sigset_t chld;
    sigemptyset(&chld);
    sigaddset(&chld, SIGCHLD);
    const timespec timeout{0, ms * 1000000L};
    sigtimedwait(&chld, nullptr, &timeout);
  }
  sigset_t previous;
};

bool run_pool(const std::vector<PoolJob>& jobs, const PoolOptions& o) {
  const ChildSignalBlocked blocked;
  const std::string exe = self_exe();
  std::vector<std::string> stderr_files;
  for (const PoolJob& j : jobs) stderr_files.push_back(j.dir + ".stderr");
  std::map<pid_t, size_t> running;
  size_t next = 0;
  auto last_wait = Clock::now();
  while (next < jobs.size() || !running.empty()) {
    if (o.stop_requested && o.stop_requested->load()) {
      end_children(running, stderr_files);
      return false;
    }
    while (static_cast<int>(running.size()) < o.jobs && next < jobs.size()) {
      std::filesystem::create_directories(std::filesystem::path(jobs[next].dir).parent_path());
      running[start_run(exe, jobs[next], stderr_files[next])] = next;
      ++next;
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, WNOHANG);
    if (pid > 0 && running.count(pid)) {
      const size_t i = running[pid];
      running.erase(pid);
      const int code = exit_code_of(status);
      std::filesystem::create_directories(jobs[i].dir);
      write_run_status(jobs[i].dir, code, read_and_remove(stderr_files[i]));
      if (o.on_done) o.on_done(jobs[i], code);
      continue;
    }
    ChildSignalBlocked::wait_for_child(200);
    if (o.on_wait && Clock::now() - last_wait > std::chrono::milliseconds(200)) {
      last_wait = Clock::now();
      o.on_wait();
    }
  }
  return true;
}

int spawn_with_stdout_pipe(const std::vector<std::string>& argv, int& stdout_fd) {
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0)
    throw Error(std::string("cannot make a pipe: ") + strerror(errno));
  const pid_t pid = fork();
  if (pid == 0) {
    dup2(fds[1], STDOUT_FILENO);
    exec_child(argv);
  }
  ::close(fds[1]);
  if (pid < 0) {
    ::close(fds[0]);
    throw Error(std::string("cannot start ") + argv[0] + ": " + std::strerror(errno));
  }
  stdout_fd = fds[0];
  return pid;
}

}  // namespace scout
