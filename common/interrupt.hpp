// SIGINT / SIGTERM / SIGHUP handling: long waits (external solvers) stop cleanly, the rest of the
// program keeps the default behaviour (terminate at once).
#pragma once
#include <string>

#include "common/error.hpp"

namespace jetgroove::common {

// The run was stopped by a signal; exit code 128 + signal as a shell would report it.
class InterruptedError : public Error {
public:
  InterruptedError(const std::string& what, int signal) : Error(what), signal_(signal) {}
  ExitCode exit_code() const override { return static_cast<ExitCode>(128 + signal_); }
  const char* kind() const override { return "interrupted"; }
  int signal() const { return signal_; }

private:
  int signal_;
};

// Installs the handlers (idempotent). A signal arriving while no InterruptScope is open
// restores the default action and re-raises it, so code that never polls still terminates.
void install_interrupt_handlers();

// While one is open, a signal only sets the flag; the scope's owner polls interrupt_signal()
// and cleans up (e.g. stops its child process) before throwing InterruptedError.
class InterruptScope {
public:
  InterruptScope();
  ~InterruptScope();
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;
};

// The signal number received since start-up, 0 if none.
int interrupt_signal();

// Throws InterruptedError naming `where` if a signal has arrived.
void throw_if_interrupted(const std::string& where);

}  // namespace jetgroove::common
