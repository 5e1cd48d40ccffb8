// Watching a forked child until a condition on its files holds (then the test signals it) or
// it exits, whatever the machine's speed: the only time limit is a safety net for a hung
// child, far above any run of these tests, and it fails with its own message.
#pragma once
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <string>
#include <thread>

namespace jetgroove::test_support {

enum class ChildWatch { Due, Exited, Hung };

// Polls due() every 2 ms. Due: due() held, the child is still running (or exited unseen: the
// caller's waitpid tells). Exited: the child ended first, its status in `status`. Hung: no
// outcome within `safety`; the child was SIGKILLed and reaped.
template <class DueFn>
ChildWatch watch_child(pid_t pid, DueFn due, int& status,
                       std::chrono::seconds safety = std::chrono::seconds(1800)) {
  const auto limit = std::chrono::steady_clock::now() + safety;
  while (std::chrono::steady_clock::now() < limit) {
    if (due()) return ChildWatch::Due;
    if (::waitpid(pid, &status, WNOHANG) == pid) return ChildWatch::Exited;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  ::kill(pid, SIGKILL);
  ::waitpid(pid, &status, 0);
  return ChildWatch::Hung;
}

// The failure text for a Hung watch: what was awaited and the limit.
inline std::string hung_message(const std::string& awaited, std::chrono::seconds safety = std::chrono::seconds(1800)) {
  return "the child neither reached " + awaited + " nor exited within the " + std::to_string(safety.count()) +
         " s safety limit (hung?); it was killed";
}

}  // namespace jetgroove::test_support
