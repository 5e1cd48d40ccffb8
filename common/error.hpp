// Typed errors thrown by library code; only main() catches them and maps them to exit codes.
#pragma once
#include <stdexcept>
#include <string>

namespace jetgroove::common {

// Exit codes of the jetgroove binary (README, "Exit codes").
enum class ExitCode : int { Ok = 0, UserError = 1, NumericsOrTool = 2, Internal = 3 };

class Error : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
  virtual ExitCode exit_code() const { return ExitCode::Internal; }
  virtual const char* kind() const { return "internal error"; }
};

// Bad case file, bad CLI argument, inconsistent settings.
class ConfigError : public Error {
public:
  using Error::Error;
  ExitCode exit_code() const override { return ExitCode::UserError; }
  const char* kind() const override { return "configuration error"; }
};

// A file that cannot be read, written, or does not hold what it should.
class IoError : public Error {
public:
  using Error::Error;
  ExitCode exit_code() const override { return ExitCode::UserError; }
  const char* kind() const override { return "input/output error"; }
};

// Non-finite values, unstable time step, energy audit failure.
class NumericsError : public Error {
public:
  using Error::Error;
  ExitCode exit_code() const override { return ExitCode::NumericsOrTool; }
  const char* kind() const override { return "numerical error"; }
};

// An external program (OpenFOAM) missing, failing or diverging.
class ExternalToolError : public Error {
public:
  using Error::Error;
  ExitCode exit_code() const override { return ExitCode::NumericsOrTool; }
  const char* kind() const override { return "external tool error"; }
};

// A broken invariant inside jetgroove: a bug, never the user's fault.
class InternalError : public Error {
public:
  using Error::Error;
};

}  // namespace jetgroove::common
