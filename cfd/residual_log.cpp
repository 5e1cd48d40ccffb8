// simpleFoam log parsing for progress, convergence and divergence detection.
#include "cfd/residual_log.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace jetgroove::cfd {

void ResidualLog::feed(std::string_view text) {
  pending_.append(text);
  std::size_t start = 0;
  for (;;) {
    const std::size_t nl = pending_.find('\n', start);
    if (nl == std::string::npos) break;
    line(std::string_view(pending_).substr(start, nl - start));
    start = nl + 1;
  }
  pending_.erase(0, start);
}

double ResidualLog::last(const std::string& field) const {
  const auto it = history_.find(field);
  if (it == history_.end()) return std::nan("");
  for (auto v = it->second.rbegin(); v != it->second.rend(); ++v)
    if (!std::isnan(*v)) return *v;
  return std::nan("");
}

namespace {

bool has_nan_token(std::string_view l) {
  // OpenFOAM prints non-finite numbers as "nan", "-nan" or "inf".
  for (std::string_view tok : {"= nan", "= -nan", "= inf", "= -inf"})
    if (l.find(tok) != std::string_view::npos) return true;
  return false;
}

}  // namespace

void ResidualLog::line(std::string_view l) {
  ++line_no_;
  if (l.rfind("Time = ", 0) == 0) {
    iteration_.push_back(std::atoi(std::string(l.substr(7)).c_str()));
    for (auto& [f, v] : history_) v.push_back(std::nan(""));
    return;
  }
  if (!fatal_line_ && (l.find("FOAM FATAL") != std::string_view::npos ||
                       l.find("sigFpe::sigHandler") != std::string_view::npos))
    fatal_line_ = line_no_;
  if (!nan_line_ && has_nan_token(l)) nan_line_ = line_no_;
  const auto pos = l.find("Solving for ");
  if (pos == std::string_view::npos || iteration_.empty()) return;
  const auto comma = l.find(',', pos);
  const auto ir = l.find("Initial residual = ", pos);
  if (comma == std::string_view::npos || ir == std::string_view::npos) return;
  const std::string field(l.substr(pos + 12, comma - pos - 12));
  const double value = std::strtod(std::string(l.substr(ir + 19)).c_str(), nullptr);
  auto& h = history_[field];
  h.resize(iteration_.size(), std::nan(""));
  h.back() = value;
}

std::string excerpt_lines(const std::string& text, int from, int to) {
  std::istringstream in(text);
  std::string l, out;
  for (int n = 1; std::getline(in, l); ++n)
    if (n >= from && n < to) out += "    " + l + "\n";
  return out;
}

std::string tail_file(const std::string& path, int n) {
  std::ifstream in(path);
  if (!in) return "";
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  std::string out;
  for (std::size_t i = lines.size() > static_cast<std::size_t>(n) ? lines.size() - n : 0; i < lines.size(); ++i)
    out += "    " + lines[i] + "\n";
  return out;
}

}  // namespace jetgroove::cfd
