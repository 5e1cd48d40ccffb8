// Progress on long work: a live bar with rate and ETA on a terminal, plain periodic
// log lines otherwise (CI logs).
#pragma once
#include <chrono>
#include <string>

namespace jetgroove::common {

class Progress {
public:
  // total: number of work units; unit: name for the rate ("steps", "it").
  Progress(std::string module, std::string label, double total, std::string unit,
           double plain_interval_s = 10.0);
  ~Progress();
  // Reports that `done` units are complete; cheap enough to call every step.
  void update(double done, const std::string& extra = "");
  void finish(const std::string& extra = "");

private:
  void draw(double done, const std::string& extra, bool final);
  std::string module_, label_, unit_;
  double total_, interval_;
  bool tty_, finished_ = false;
  std::chrono::steady_clock::time_point start_, last_;
};

// "1h02m", "3m05s", "12.3s"
std::string format_duration(double seconds);

}  // namespace jetgroove::common
