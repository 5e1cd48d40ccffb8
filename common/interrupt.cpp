// Signal flag and deferral scopes (see interrupt.hpp). The handler only touches lock-free
// atomics and calls async-signal-safe functions (signal, raise).
#include "common/interrupt.hpp"

#include <atomic>
#include <csignal>
#include <cstring>

namespace jetgroove::common {
namespace {

std::atomic<int> g_signal{0};
std::atomic<int> g_scopes{0};
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs lock-free atomics");

constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP};

extern "C" void on_signal(int sig) {
  g_signal.store(sig);
  if (g_scopes.load() == 0) {  // nobody polls: behave as if no handler were installed
    std::signal(sig, SIG_DFL);
    std::raise(sig);
  }
}

}  // namespace

void install_interrupt_handlers() {
  for (int sig : kSignals) {
    struct sigaction sa {};
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESTART;
    sigaction(sig, &sa, nullptr);
  }
}

InterruptScope::InterruptScope() { g_scopes.fetch_add(1); }
InterruptScope::~InterruptScope() { g_scopes.fetch_sub(1); }

int interrupt_signal() { return g_signal.load(); }

void throw_if_interrupted(const std::string& where) {
  const int sig = g_signal.load();
  if (sig != 0)
    throw InterruptedError(where + ": stopped by signal " + std::to_string(sig) + " (" +
                               strsignal(sig) + ")", sig);
}

}  // namespace jetgroove::common
