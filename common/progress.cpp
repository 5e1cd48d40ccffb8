// Progress bar / periodic progress lines.
#include "common/progress.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>

#include "common/log.hpp"

namespace jetgroove::common {

std::string format_duration(double s) {
  if (!std::isfinite(s) || s < 0) return "--";
  char buf[32];
  if (s < 60) std::snprintf(buf, sizeof buf, "%.1fs", s);
  else if (s < 3600) std::snprintf(buf, sizeof buf, "%dm%02ds", int(s) / 60, int(s) % 60);
  else std::snprintf(buf, sizeof buf, "%dh%02dm", int(s) / 3600, (int(s) % 3600) / 60);
  return buf;
}

Progress::Progress(std::string module, std::string label, double total, std::string unit,
                   double plain_interval_s)
    : module_(std::move(module)), label_(std::move(label)), unit_(std::move(unit)),
      total_(total), interval_(plain_interval_s),
      tty_(isatty(STDERR_FILENO) && log_level() <= LogLevel::Info),
      start_(std::chrono::steady_clock::now()), last_(start_) {}

Progress::~Progress() {
  if (!finished_ && tty_) std::fprintf(stderr, "\n");
}

void Progress::update(double done, const std::string& extra) {
  const auto now = std::chrono::steady_clock::now();
  const double since = std::chrono::duration<double>(now - last_).count();
  if (since < (tty_ ? 0.2 : interval_)) return;
  last_ = now;
  draw(done, extra, false);
}

void Progress::finish(const std::string& extra) {
  if (finished_) return;
  draw(total_, extra, true);
  finished_ = true;
}

void Progress::draw(double done, const std::string& extra, bool final) {
  const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double frac = total_ > 0 ? std::min(1.0, done / total_) : 1.0;
  const double rate = el > 0 ? done / el : 0.0;
  const double eta = rate > 0 ? (total_ - done) / rate : NAN;
  char line[256];
  if (tty_) {
    const int width = 30, fill = int(frac * width);
    std::string bar(fill, '#');
    bar.resize(width, ' ');
    std::snprintf(line, sizeof line, "\r%s [%s] %5.1f%% %.3g %s/s ETA %s %s", label_.c_str(),
                  bar.c_str(), 100 * frac, rate, unit_.c_str(),
                  final ? "done" : format_duration(eta).c_str(), extra.c_str());
    std::fprintf(stderr, "%s\033[K%s", line, final ? "\n" : "");
    std::fflush(stderr);
  } else {
    std::snprintf(line, sizeof line, "%s %5.1f%% (%.6g/%.6g %s, %.3g %s/s, ETA %s) %s",
                  label_.c_str(), 100 * frac, done, total_, unit_.c_str(), rate, unit_.c_str(),
                  final ? "done" : format_duration(eta).c_str(), extra.c_str());
    log_line(LogLevel::Info, module_.c_str(), line);
  }
}

}  // namespace jetgroove::common
