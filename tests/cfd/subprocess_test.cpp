// Child processes of the cfd stage: exit status, missing programs, and a SIGTERM to jetgroove
// stopping the child instead of leaving it running (each test case runs in its own process).
#include "cfd/subprocess.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <filesystem>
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
