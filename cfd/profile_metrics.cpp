// Stagnation increment, half width and core-length fit of pressure profiles.
#include "cfd/profile_metrics.hpp"

#include <cmath>
#include <limits>

#include "common/error.hpp"

namespace jetgroove::cfd {

double stagnation_increment(const Profile& pr, double pb) { return pr.p.front() - pb; }

double half_width(const Profile& pr, double pb) {
  const double half = 0.5 * stagnation_increment(pr, pb);
  for (std::size_t i = 1; i < pr.r.size(); ++i) {
    const double a = pr.p[i - 1] - pb, b = pr.p[i] - pb;
    if (b <= half && a > half) return pr.r[i - 1] + (a - half) / (a - b) * (pr.r[i] - pr.r[i - 1]);
  }
  return std::numeric_limits<double>::quiet_NaN();
}

CoreFit fit_core_length(const std::vector<double>& s, const std::vector<double>& p0) {
  if (s.size() != p0.size() || s.size() < 3)
    throw common::NumericsError("fit_core_length: needs at least 3 (standoff, p0) pairs of equal length");
  CoreFit best;
  double best_sse = std::numeric_limits<double>::infinity();
  for (double xc = s.front(); xc <= 4 * s.back(); xc *= 1.001) {
    // Model p0 = p_core * g(s), g = min(1, (xc/s)^2): least-squares p_core = sum(g p0) / sum(g^2).
    double gp = 0, gg = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      const double g = s[i] <= xc ? 1.0 : (xc / s[i]) * (xc / s[i]);
      gp += g * p0[i], gg += g * g;
    }
    const double pc = gp / gg;
    double sse = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      const double g = s[i] <= xc ? 1.0 : (xc / s[i]) * (xc / s[i]);
      sse += (p0[i] - pc * g) * (p0[i] - pc * g);
    }
    if (sse < best_sse) best_sse = sse, best = {xc, pc, std::sqrt(sse / s.size())};
  }
  return best;
}

}  // namespace jetgroove::cfd
