// posix_spawn-based child processes with log files (no shell, no OpenFOAM linking).
#include "cfd/subprocess.hpp"

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstring>
#include <map>
#include <thread>

#include "common/error.hpp"
#include "common/interrupt.hpp"
#include "common/log.hpp"

extern char** environ;

namespace jetgroove::cfd {
using common::cat;

std::string ProcessResult::describe() const {
  if (signal != 0) return cat("killed by signal ", signal, " (", strsignal(signal), ")");
  return cat("exit code ", exit_code);
}

namespace {

std::vector<std::string> child_environment(const ProcessSpec& spec) {
  std::map<std::string, std::string> env;
  for (char** e = environ; e && *e; ++e) {
    const std::string kv = *e;
    const auto eq = kv.find('=');
    if (eq != std::string::npos) env[kv.substr(0, eq)] = kv.substr(eq + 1);
  }
  for (const auto& [k, v] : spec.env) env[k] = v;
  std::vector<std::string> out;
  for (const auto& [k, v] : env) out.push_back(k + "=" + v);
  return out;
}

std::vector<char*> c_strings(std::vector<std::string>& v) {
  std::vector<char*> out;
  for (auto& s : v) out.push_back(s.data());
  out.push_back(nullptr);
  return out;
}

// posix_spawn with the log as stdout+stderr, /dev/null as stdin, and cwd; returns the pid.
pid_t spawn(const ProcessSpec& spec) {
  const std::string& prog = spec.argv.at(0);
  if (::access(prog.c_str(), X_OK) != 0)
    throw common::ExternalToolError(cat(prog, ": program not found or not executable (", std::strerror(errno), ")"));
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 1, spec.log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  if (!spec.cwd.empty()) posix_spawn_file_actions_addchdir_np(&fa, spec.cwd.c_str());
  std::vector<std::string> args = spec.argv, env = child_environment(spec);
  std::vector<char*> argv = c_strings(args), envp = c_strings(env);
  // Its own process group, so a stop reaches what it started too (a wrapper script's solver).
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attr, 0);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, prog.c_str(), &fa, &attr, argv.data(), envp.data());
  posix_spawnattr_destroy(&attr);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) throw common::ExternalToolError(cat(prog, ": cannot start: ", std::strerror(rc), " (log ", spec.log.string(), ")"));
  return pid;
}

// Waits until the child exits or `interval` has passed, whichever is first. A pidfd becomes
// readable when the child exits, so a short program is not held for a whole poll interval
// (a fixed sleep did: blockMesh 0.5 s wall for 0.14 s CPU). Without pidfds (kernel < 5.3),
// a plain sleep.
class ChildWait {
public:
  explicit ChildWait(pid_t pid) : fd_(static_cast<int>(::syscall(SYS_pidfd_open, pid, 0))) {}
  ~ChildWait() {
    if (fd_ >= 0) ::close(fd_);
  }
  ChildWait(const ChildWait&) = delete;
  ChildWait& operator=(const ChildWait&) = delete;
  void wait(std::chrono::duration<double> interval) const {
    if (fd_ < 0) {
      std::this_thread::sleep_for(interval);
      return;
    }
    struct pollfd p {fd_, POLLIN, 0};
    const double ms = std::ceil(interval.count() * 1e3);
    ::poll(&p, 1, static_cast<int>(std::min(ms, 3.6e6)));  // EINTR: the caller checks the flag
  }

private:
  int fd_;
};

}  // namespace

void stop_process_group(int pid) { ::kill(-static_cast<pid_t>(pid), SIGTERM); }

ProcessResult run_process(const ProcessSpec& spec, const PollFn& poll, double poll_interval_s) {
  const auto start = std::chrono::steady_clock::now();
  const common::InterruptScope scope;  // SIGTERM/SIGINT stop the child here, not orphan it
  const pid_t pid = spawn(spec);
  const ChildWait child(pid);
  const auto interval = std::chrono::duration<double>(poll_interval_s);
  int status = 0;
  struct rusage usage {};
  for (;;) {
    const pid_t r = ::wait4(pid, &status, WNOHANG, &usage);
    if (r == pid) break;
    if (r < 0 && errno != EINTR) throw common::ExternalToolError(cat(spec.argv[0], ": waitpid failed: ", std::strerror(errno)));
    try {
      if (poll) poll(pid);
      common::throw_if_interrupted(cat(spec.argv[0], " (log ", spec.log.string(), ")"));
    } catch (...) {  // never leave an orphan solver running behind an exception
      stop_process_group(pid);
      ::waitpid(pid, &status, 0);
      throw;
    }
    child.wait(interval);
  }
  // A group stopped by a signal may still hold the leader's children for a moment (a shell
  // killed mid-command leaves that command): wait, at most 1 s, until they are gone, so the
  // caller does not race them on the case directory.
  if (WIFSIGNALED(status))
    for (int k = 0; k < 100 && ::kill(-pid, 0) == 0; ++k) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ProcessResult res;
  res.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  res.cpu_s = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
              1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
  if (WIFSIGNALED(status)) res.signal = WTERMSIG(status);
  else res.exit_code = WEXITSTATUS(status);
  return res;
}

}  // namespace jetgroove::cfd
