// Incremental parser of a simpleFoam log: iteration count, initial residual per field and
// iteration, and the signs of trouble (NaN, FOAM FATAL ERROR, floating point exception).
#pragma once
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace jetgroove::cfd {

class ResidualLog {
public:
  // Feeds more log text (any chunking; incomplete last lines are kept for the next call).
  void feed(std::string_view text);

  int iterations() const { return static_cast<int>(iteration_.size()); }  // "Time = N" lines seen
  int last_iteration() const { return iteration_.empty() ? 0 : iteration_.back(); }
  // Initial residual of `field` (Ux, Uy, Uz, p, k, omega, epsilon) per iteration, aligned
  // with iteration_numbers(); NaN where the field was not solved.
  const std::map<std::string, std::vector<double>>& history() const { return history_; }
  const std::vector<int>& iteration_numbers() const { return iteration_; }
  // Last initial residual of a field, NaN if never seen.
  double last(const std::string& field) const;

  bool saw_nan() const { return nan_line_ > 0; }
  bool saw_fatal() const { return fatal_line_ > 0; }
  // 1-based line of the first sign of trouble (NaN or fatal error), 0 if none.
  int trouble_line() const { return nan_line_ ? nan_line_ : fatal_line_; }
  int lines() const { return line_no_; }

private:
  void line(std::string_view l);
  std::string pending_;
  int line_no_ = 0, nan_line_ = 0, fatal_line_ = 0;
  std::vector<int> iteration_;
  std::map<std::string, std::vector<double>> history_;
};

// Lines [from, to) (1-based, clamped) of a text, for error excerpts.
std::string excerpt_lines(const std::string& text, int from, int to);
// The last n lines of a file ("" if unreadable).
std::string tail_file(const std::string& path, int n);

}  // namespace jetgroove::cfd
