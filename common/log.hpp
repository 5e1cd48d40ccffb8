// Leveled, module-named log lines: "[  12.3s] INFO  fdem: message". Thread-safe.
#pragma once
#include <sstream>
#include <string>

namespace jetgroove::common {

enum class LogLevel { Debug = 0, Info = 1, Warn = 2, Error = 3, Quiet = 4 };

// Process-wide verbosity, set once by main() from --verbose/--quiet.
void set_log_level(LogLevel level);
LogLevel log_level();
void log_line(LogLevel level, const char* module, const std::string& text);

// Stream-style line builder: LogStream(LogLevel::Info, "cfd") << "meshing " << n;
class LogStream {
public:
  LogStream(LogLevel level, const char* module) : level_(level), module_(module) {}
  ~LogStream() { log_line(level_, module_, os_.str()); }
  LogStream(const LogStream&) = delete;
  LogStream& operator=(const LogStream&) = delete;
  template <class T>
  LogStream& operator<<(const T& v) {
    os_ << v;
    return *this;
  }

private:
  LogLevel level_;
  const char* module_;
  std::ostringstream os_;
};

inline LogStream log_debug(const char* m) { return {LogLevel::Debug, m}; }
inline LogStream log_info(const char* m) { return {LogLevel::Info, m}; }
inline LogStream log_warn(const char* m) { return {LogLevel::Warn, m}; }
inline LogStream log_error(const char* m) { return {LogLevel::Error, m}; }

// Concatenate anything streamable into a string (used to build error messages).
template <class... Args>
std::string cat(const Args&... args) {
  std::ostringstream os;
  os.precision(10);
  (os << ... << args);
  return os.str();
}

}  // namespace jetgroove::common
