// Runs the jetgroove binary (path given by the JETGROOVE_BINARY compile definition) with
// arguments, capturing stdout+stderr and the exit status. Shared by the CLI-level tests.
#pragma once
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace jetgroove::test_support {

struct Outcome {
  int status;          // exit status, -1 if killed by a signal
  std::string output;  // stdout and stderr, interleaved
};

// prefix: shell commands run first in the same sh (e.g. "ulimit -f 16; trap '' XFSZ").
inline Outcome run_binary(const std::string& args, const std::string& prefix = ":") {
  const std::string cmd = prefix + "; exec " + std::string(JETGROOVE_BINARY) + " " + args + " 2>&1";
  std::FILE* p = ::popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 512> buf{};
  while (p && std::fgets(buf.data(), buf.size(), p)) out += buf.data();
  const int rc = p ? ::pclose(p) : -1;
  return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, out};
}

}  // namespace jetgroove::test_support
