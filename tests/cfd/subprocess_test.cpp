// Child processes of the cfd stage: exit status, missing programs, and a SIGTERM to jetgroove
// stopping the child instead of leaving it running (each test case runs in its own process).
#include "cfd/subprocess.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "common/error.hpp"
#include "common/interrupt.hpp"

namespace fs = std::filesystem;
using namespace jetgroove;

namespace {

fs::path temp_log(const char* name) {
  return fs::temp_directory_path() / (std::string("jetgroove_subprocess_") + name + "_" +
                                      std::to_string(::getpid()) + ".log");
}

}  // namespace

TEST(Subprocess, ReportsExitCodeAndOutput) {
  const fs::path log = temp_log("exit");
  const cfd::ProcessResult r = cfd::run_process({{"/bin/sh", "-c", "echo hello; exit 3"}, {}, log, {}});
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_EQ(r.describe(), "exit code 3");
  EXPECT_EQ(fs::file_size(log), 6u);  // "hello\n" went to the log
  fs::remove(log);
}

TEST(Subprocess, MissingProgramIsAnExternalToolError) {
  EXPECT_THROW(cfd::run_process({{"/nonexistent/simpleFoam"}, {}, temp_log("missing"), {}}),
               common::ExternalToolError);
}

TEST(Subprocess, SigtermStopsTheChildAndThrowsInterrupted) {
  common::install_interrupt_handlers();
  const fs::path log = temp_log("term");
  std::atomic<int> child{0};
  int signal_seen = 0;
  common::ExitCode code = common::ExitCode::Ok;
  std::thread worker([&] {
    try {
      cfd::run_process({{"/bin/sleep", "30"}, {}, log, {}}, [&](int pid) { child = pid; }, 0.02);
    } catch (const common::InterruptedError& e) {
      signal_seen = e.signal();
      code = e.exit_code();
    }
  });
  while (child == 0) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ASSERT_EQ(::kill(::getpid(), SIGTERM), 0);  // the process survives: a scope is open
  worker.join();
  EXPECT_EQ(signal_seen, SIGTERM);
  EXPECT_EQ(static_cast<int>(code), 128 + SIGTERM);
  // The child was stopped and reaped: its pid no longer exists.
  EXPECT_EQ(::kill(child, 0), -1);
  EXPECT_EQ(errno, ESRCH);
  fs::remove(log);
}

// The child's exit ends the wait at once: with a poll interval far longer than the child
// runs, run_process returns after the child, not after the interval (a fixed sleep between
// polls held every short OpenFOAM program, blockMesh 0.14 s CPU, for 0.5 s of wall time).
// The bound is the interval itself, 60 s for a child that sleeps 0.1 s: not a speed goal.
TEST(Subprocess, ChildExitEndsTheWaitBeforeThePollInterval) {
  const fs::path log = temp_log("exitwait");
  int polls = 0;
  const double interval = 60;  // [s]
  const cfd::ProcessResult r =
      cfd::run_process({{"/bin/sleep", "0.1"}, {}, log, {}}, [&](int) { ++polls; }, interval);
  EXPECT_TRUE(r.ok()) << r.describe();
  EXPECT_EQ(polls, 1);  // once after the start; the exit came before the next interval
  EXPECT_LT(r.wall_s, interval) << "the wait ran to the poll interval instead of the child's exit";
  fs::remove(log);
}

// The CPU time counts what the child waited for (OpenFOAM programs run no shell, but a
// wrapper script would): a shell runs a busy grandchild and reports, with `times`, the CPU
// its children used; run_process must report at least that. Reference: the shell's own
// times(2) account; tolerance 0.01 s, its print resolution.
TEST(Subprocess, CpuTimeIncludesTheDescendantsTheChildWaitedFor) {
  const fs::path log = temp_log("cpu");
  const cfd::ProcessResult r = cfd::run_process(
      {{"/bin/sh", "-c", "sh -c 'i=0; while [ $i -lt 300000 ]; do i=$((i+1)); done'; times"}, {}, log, {}});
  ASSERT_TRUE(r.ok()) << r.describe();
  std::ifstream in(log);
  std::string self_line, children_line;
  std::getline(in, self_line);
  std::getline(in, children_line);
  double um = 0, us = 0, sm = 0, ss = 0;  // children's user and system time: "0m0.27s 0m0.00s"
  ASSERT_EQ(std::sscanf(children_line.c_str(), "%lfm%lfs %lfm%lfs", &um, &us, &sm, &ss), 4) << children_line;
  const double children_cpu = 60 * um + us + 60 * sm + ss;  // [s]
  EXPECT_GT(children_cpu, 0.02) << "the busy loop used no measurable CPU: the test checks nothing";
  EXPECT_GE(r.cpu_s, children_cpu - 0.01) << "run_process missed the grandchild's CPU time";
  fs::remove(log);
}
