// Runs an external program (OpenFOAM) as a child process via posix_spawn, with its output
// in a log file, extra environment variables, and a poll callback while it runs.
#pragma once
#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace jetgroove::cfd {

struct ProcessSpec {
  std::vector<std::string> argv;  // argv[0] is the program's full path
  std::filesystem::path cwd;      // working directory of the child
  std::filesystem::path log;      // stdout and stderr go here (truncated)
  std::vector<std::pair<std::string, std::string>> env;  // added to / replacing the parent's
};

struct ProcessResult {
  int exit_code = -1;  // exit status, -1 if killed by a signal
  int signal = 0;      // terminating signal, 0 if it exited
  double wall_s = 0;   // [s] wall time
  double cpu_s = 0;    // [s] user + system CPU time of the child, its threads and the descendants it waited for
  bool ok() const { return signal == 0 && exit_code == 0; }
  std::string describe() const;  // "exit code 1" / "killed by signal 8 (Floating point exception)"
};

// Called once after the start and then about every poll_interval seconds with the child's
// pid while it runs. The child's exit ends the wait at once, not at the next interval.
using PollFn = std::function<void(int pid)>;

// Starts the child and waits for it. Throws ExternalToolError if it cannot be started
// (program missing or not executable), never for a non-zero exit: the caller decides.
ProcessResult run_process(const ProcessSpec& spec, const PollFn& poll = {}, double poll_interval_s = 0.25);

// SIGTERM to a child started by run_process and to everything it started (its process group).
void stop_process_group(int pid);

}  // namespace jetgroove::cfd
