// Standoff decay fit (peak law in log space, core length by a 1-D search) and width law.
#include "coupling/standoff_decay.hpp"

#include "coupling/golden_section.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "common/error.hpp"
#include "common/log.hpp"

namespace jetgroove::coupling {

using common::cat;

double DecayFit::p0(double s) const {
  return s <= x_c ? p_core : p_core * std::pow(x_c / s, n);
}

namespace {

struct LogFit {
  double ln_p_core = 0, n = 0, ssr = 0;
  bool n_determined = false;
};

// Linear least squares for (ln p_core, n) at fixed x_c: ln p0_i = L - n max(0, ln(s_i / x_c)).
LogFit log_fit(const std::vector<double>& s, const std::vector<double>& ln_p0, double x_c,
               double n_default) {
  Eigen::Matrix2d ata = Eigen::Matrix2d::Zero();
  Eigen::Vector2d atb = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < s.size(); ++i) {
    const Eigen::Vector2d row(1.0, -std::max(0.0, std::log(s[i] / x_c)));
    ata += row * row.transpose();
    atb += row * ln_p0[i];
  }
  LogFit f;
  // n is determined only with two distinct standoffs, at least one beyond the core.
  const double det = ata.determinant();
  f.n_determined = ata(1, 1) > 0 && det > 1e-12 * ata(0, 0) * ata(1, 1);
  if (f.n_determined) {
    const Eigen::Vector2d c = ata.ldlt().solve(atb);
    f.ln_p_core = c(0);
    f.n = c(1);
  } else {
    f.n = n_default;
    f.ln_p_core = 0;
    for (std::size_t i = 0; i < s.size(); ++i)
      f.ln_p_core += ln_p0[i] + n_default * std::max(0.0, std::log(s[i] / x_c));
    f.ln_p_core /= double(s.size());
  }
  for (std::size_t i = 0; i < s.size(); ++i)
    f.ssr += std::pow(ln_p0[i] - f.ln_p_core + f.n * std::max(0.0, std::log(s[i] / x_c)), 2);
  return f;
}

// Best x_c in [s.front(), s.back()]: log scan, then golden section in the best bracket.
double search_x_c(const std::vector<double>& s, const std::vector<double>& ln_p0, double n_def) {
  const auto ssr = [&](double x) { return log_fit(s, ln_p0, x, n_def).ssr; };
  const double lo = s.front(), hi = s.back();
  const int m = 400;
  double best_x = lo, best = ssr(lo);
  for (int i = 1; i < m; ++i) {
    const double x = lo * std::pow(hi / lo, double(i) / (m - 1));
    const double v = ssr(x);
    if (v < best) best = v, best_x = x;
  }
  const double step = std::pow(hi / lo, 1.0 / (m - 1));
  const double a = std::max(lo, best_x / step), b = std::min(hi, best_x * step);
  return golden_section(ssr, a, b, 1e-13);
}

void check_series(const std::vector<double>& s, const std::vector<double>& p0) {
  if (s.empty() || s.size() != p0.size())
    throw common::NumericsError(cat("standoff decay: need one peak per standoff, got ", s.size(),
                                    " standoffs and ", p0.size(), " peaks"));
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!(s[i] > 0) || !(p0[i] > 0) || (i > 0 && !(s[i] > s[i - 1])))
      throw common::NumericsError(cat("standoff decay: standoffs must be positive and strictly "
                                      "increasing and peaks positive; got s[", i, "] = ", s[i],
                                      " m, p0[", i, "] = ", p0[i], " Pa"));
  }
}

}  // namespace

DecayFit fit_decay(const std::vector<double>& s, const std::vector<double>& p0,
                   double x_c_default, double n_default) {
  check_series(s, p0);
  std::vector<double> ln_p0(p0.size());
  std::transform(p0.begin(), p0.end(), ln_p0.begin(), [](double v) { return std::log(v); });
  DecayFit d;
  d.x_c = x_c_default;
  if (s.size() >= 3) {
    const double x = search_x_c(s, ln_p0, n_default);
    const LogFit at_x = log_fit(s, ln_p0, x, n_default);
    const LogFit all_far = log_fit(s, ln_p0, s.front(), n_default);
    // The knee is identified only if it beats the no-core model (x_c <= s_1, where x_c and
    // p_core are not separable) and the core lies inside the data.
    const bool interior = x > s.front() * (1 + 1e-9) && x < s.back() * (1 - 1e-9);
    if (interior && at_x.n_determined && at_x.ssr < all_far.ssr * (1 - 1e-9) + 1e-300) {
      d.x_c = x;
      d.x_c_fitted = true;
    } else if (x < std::sqrt(s.front() * s.back())) {
      d.x_c = std::min(x_c_default, s.front());  // every standoff beyond the core
    } else {
      d.x_c = std::max(x_c_default, s.back());   // every standoff inside the core
    }
  }
  const LogFit f = log_fit(s, ln_p0, d.x_c, n_default);
  d.p_core = std::exp(f.ln_p_core);
  d.n = f.n;
  d.n_fitted = f.n_determined;
  d.rms_log = std::sqrt(f.ssr / double(s.size()));
  if (s.size() == 1) d.note = "single standoff: x_c and n are defaults, width held";
  else if (!d.x_c_fitted && !d.n_fitted) d.note = "x_c and n are defaults (no standoff beyond the core)";
  else if (!d.x_c_fitted) d.note = "x_c is the default (the data do not locate the end of the core)";
  else if (!d.n_fitted) d.note = "n is the default";
  return d;
}

double WidthLaw::width(double s) const { return s <= x_c ? w_core : w_core * std::pow(s / x_c, m); }

WidthLaw fit_width_law(const std::vector<double>& s, const std::vector<double>& w,
                       const DecayFit& decay) {
  if (s.empty() || s.size() != w.size())
    throw common::NumericsError(cat("width law: need one width per standoff, got ", s.size(),
                                    " and ", w.size()));
  std::vector<double> ln_w(w.size());
  for (std::size_t i = 0; i < w.size(); ++i) {
    if (!(w[i] > 0))
      throw common::NumericsError(cat("width law: width ", w[i], " m at standoff ", s[i],
                                      " m is not positive"));
    ln_w[i] = std::log(w[i]);
  }
  // Same linear least squares as the peak law, with the growth exponent as -m.
  const LogFit f = log_fit(s, ln_w, decay.x_c, -decay.n / 2.0);
  WidthLaw law;
  law.x_c = decay.x_c;
  law.w_core = std::exp(f.ln_p_core);
  law.m = -f.n;
  law.w_fitted = s.size() >= 2;
  law.m_fitted = f.n_determined;
  law.rms_log = std::sqrt(f.ssr / double(s.size()));
  return law;
}

}  // namespace jetgroove::coupling
