// Profile shapes, their least-squares fits (variable projection for the one-width shapes,
// Levenberg-Marquardt for the super-Gaussian) and the fit-quality metrics.
#include "coupling/profile_shape.hpp"

#include "coupling/golden_section.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "common/config.hpp"
#include "common/error.hpp"
#include "common/log.hpp"

namespace jetgroove::coupling {

using common::cat;

namespace {
constexpr double kLn2 = 0.69314718055994530942;
}

double unit_shape(ShapeKind kind, double x, double exponent) {
  switch (kind) {
    case ShapeKind::Quadratic: return x < 1.0 ? 1.0 - x * x : 0.0;
    case ShapeKind::Gaussian: return std::exp(-kLn2 * x * x);
    case ShapeKind::SuperGaussian: return std::exp(-kLn2 * std::pow(x, exponent));
  }
  return 0.0;
}

double ShapeFit::value(double r) const { return p0 * unit_shape(kind, r / width, exponent); }

double ShapeFit::force() const {
  switch (kind) {
    case ShapeKind::Quadratic: return M_PI * p0 * width * width / 2.0;
    case ShapeKind::Gaussian: return M_PI * p0 * width * width / kLn2;
    case ShapeKind::SuperGaussian: {
      // integral of exp(-ln2 x^k) 2 pi x dx = 2 pi Gamma(2/k) / (k ln2^(2/k))
      const double k = exponent;
      return 2.0 * M_PI * p0 * width * width * std::tgamma(2.0 / k) / (k * std::pow(kLn2, 2.0 / k));
    }
  }
  return 0.0;
}

double ShapeFit::half_radius() const {
  return kind == ShapeKind::Quadratic ? width / std::sqrt(2.0) : width;
}

double ShapeFit::support_radius(double rel) const {
  if (kind == ShapeKind::Quadratic) return width;
  return width * std::pow(std::log(1.0 / rel) / kLn2, 1.0 / exponent);
}

double trapezoid_force(const std::vector<double>& r, const std::vector<double>& dp) {
  double f = 0.0;
  for (std::size_t i = 1; i < r.size(); ++i)
    f += 0.5 * (r[i] - r[i - 1]) * (dp[i] * r[i] + dp[i - 1] * r[i - 1]);
  return 2.0 * M_PI * f;
}

// ------------------------------------------------------------- data measures

namespace {

// c0 of an even polynomial c0 + c1 r^2 (+ c2 r^4) fitted to the points with r < r_lim.
double even_poly_peak(const IncrementProfile& p, double r_lim) {
  std::vector<std::size_t> idx;
  for (std::size_t i = 0; i < p.r.size() && p.r[i] < r_lim; ++i) idx.push_back(i);
  if (idx.size() < 3) return p.dp.front();
  // Normal equations in fixed-size matrices (scaled x = r / r_lim for conditioning).
  const bool quartic = idx.size() >= 8;
  Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
  Eigen::Vector3d atb = Eigen::Vector3d::Zero();
  for (std::size_t i : idx) {
    const double x2 = (p.r[i] / r_lim) * (p.r[i] / r_lim);
    const Eigen::Vector3d row(1.0, x2, quartic ? x2 * x2 : 0.0);
    ata += row * row.transpose();
    atb += row * p.dp[i];
  }
  if (!quartic) ata(2, 2) = 1.0;  // c2 = 0
  return ata.ldlt().solve(atb)(0);
}

double half_crossing(const IncrementProfile& p, double p0) {
  for (std::size_t i = 1; i < p.r.size(); ++i)
    if (p.dp[i] < 0.5 * p0) {
      const double w = (p.dp[i - 1] - 0.5 * p0) / (p.dp[i - 1] - p.dp[i]);
      return p.r[i - 1] + std::clamp(w, 0.0, 1.0) * (p.r[i] - p.r[i - 1]);
    }
  throw common::NumericsError(cat("profile at standoff ", p.standoff, " m: the increment never "
                                  "falls to half its peak (", 0.5 * p0, " Pa) within r <= ",
                                  p.r.back(), " m; extend the profile"));
}

void check_profile(const IncrementProfile& p) {
  if (p.r.size() < 4 || p.r.size() != p.dp.size())
    throw common::NumericsError(cat("profile at standoff ", p.standoff, " m: need >= 4 points "
                                    "with r and dp of equal length, got ", p.r.size(), " and ",
                                    p.dp.size()));
}

}  // namespace

double data_peak(const IncrementProfile& p) {
  check_profile(p);
  // The point nearest the axis starts the estimate; two passes refine the core window.
  double p0 = *std::max_element(p.dp.begin(), p.dp.begin() + std::min<std::size_t>(3, p.dp.size()));
  if (!(p0 > 0))
    throw common::NumericsError(cat("profile at standoff ", p.standoff, " m: no positive "
                                    "increment near the axis (dp = ", p0, " Pa)"));
  for (int pass = 0; pass < 2; ++pass) p0 = even_poly_peak(p, 0.75 * half_crossing(p, p0));
  return p0;
}

double data_half_radius(const IncrementProfile& p) { return half_crossing(p, data_peak(p)); }

// ------------------------------------------------------------- one-width fits

namespace {

struct Window {
  std::vector<double> r, d;  // [m], [Pa]
};

Window fit_window(const IncrementProfile& p, const FitOptions& o, double* rh_out) {
  const double rh = data_half_radius(p);
  std::vector<double> r, d;
  for (std::size_t i = 0; i < p.r.size(); ++i)
    if (p.r[i] < o.window * rh) {
      r.push_back(p.r[i]);
      d.push_back(p.dp[i]);
    }
  *rh_out = rh;
  return Window{std::move(r), std::move(d)};
}

// Best amplitude of a unit shape at fixed width, and the residual sum of squares.
struct Projection {
  double p0 = 0, ssr = 0;
};

Projection project(const Window& w, ShapeKind kind, double width, double k) {
  std::vector<double> g(w.r.size());
  double gg = 0, gd = 0;
  for (std::size_t i = 0; i < g.size(); ++i) {
    g[i] = unit_shape(kind, w.r[i] / width, k);
    gg += g[i] * g[i];
    gd += g[i] * w.d[i];
  }
  Projection pr;
  pr.p0 = gg > 0 ? std::max(0.0, gd / gg) : 0.0;  // constraint p0 >= 0
  for (std::size_t i = 0; i < g.size(); ++i) pr.ssr += std::pow(w.d[i] - pr.p0 * g[i], 2);
  return pr;
}

// Minimum of f on [lo, hi]: log-spaced scan, then golden section in the best bracket.
template <class F>
double minimize_1d(F f, double lo, double hi) {
  const int n = 80;
  std::vector<double> x(n), y(n);
  for (int i = 0; i < n; ++i) {
    x[i] = lo * std::pow(hi / lo, double(i) / (n - 1));
    y[i] = f(x[i]);
  }
  const int best = int(std::min_element(y.begin(), y.end()) - y.begin());
  const double a = x[std::max(0, best - 1)], b = x[std::min(n - 1, best + 1)];
  return golden_section(f, a, b, 1e-14);
}

ShapeFit one_width_fit(const IncrementProfile& p, const FitOptions& o, ShapeKind kind,
                       const char* name, double width_per_rh) {
  double rh = 0;
  const Window w = fit_window(p, o, &rh);
  const auto ssr = [&](double width) { return project(w, kind, width, 2.0).ssr; };
  const double guess = width_per_rh * rh;
  ShapeFit fit;
  fit.shape = name;
  fit.kind = kind;
  fit.width = minimize_1d(ssr, 0.3 * guess, 3.0 * guess);
  fit.p0 = project(w, kind, fit.width, 2.0).p0;
  return fit;
}

}  // namespace

ShapeFit fit_quadratic(const IncrementProfile& p, const FitOptions& o) {
  return one_width_fit(p, o, ShapeKind::Quadratic, "quadratic", std::sqrt(2.0));
}

ShapeFit fit_gaussian(const IncrementProfile& p, const FitOptions& o) {
  return one_width_fit(p, o, ShapeKind::Gaussian, "gaussian", 1.0);
}

ShapeFit fit_quadratic_force(const IncrementProfile& p, const FitOptions&) {
  ShapeFit fit;
  fit.shape = "quadratic_force";
  fit.kind = ShapeKind::Quadratic;
  fit.p0 = data_peak(p);
  const double force = trapezoid_force(p.r, p.dp);
  if (!(force > 0))
    throw common::NumericsError(cat("profile at standoff ", p.standoff, " m: force integral ",
                                    force, " N is not positive; cannot force-match"));
  fit.width = std::sqrt(2.0 * force / (M_PI * fit.p0));  // a = sqrt(2 F / (pi p0))
  return fit;
}

// ------------------------------------------------------------- super-Gaussian

namespace {

// Sum of squared residuals of m = p0 exp(-ln2 x^k), x = r / rh, and (optionally) the
// Gauss-Newton normal equations, in the scaled parameters q = (p0 / p0s, rh / rhs, k) so
// that they are well conditioned. Fixed-size accumulation: no dynamic Eigen products.
double sg_residual(const Window& w, const Eigen::Vector3d& q, const Eigen::Vector3d& scale,
                   Eigen::Matrix3d* jtj, Eigen::Vector3d* jtr) {
  const double p0 = q(0) * scale(0), rh = q(1) * scale(1), k = q(2);
  double ssr = 0;
  if (jtj) jtj->setZero(), jtr->setZero();
  for (std::size_t i = 0; i < w.r.size(); ++i) {
    const double x = w.r[i] / rh;
    const double xk = x > 0 ? std::pow(x, k) : 0.0;
    const double e = std::exp(-kLn2 * xk);
    const double res = w.d[i] - p0 * e;
    ssr += res * res;
    if (!jtj) continue;
    const Eigen::Vector3d row(e * scale(0), p0 * e * kLn2 * k * xk / rh * scale(1),
                              x > 0 ? -p0 * e * kLn2 * xk * std::log(x) : 0.0);
    *jtj += row * row.transpose();
    *jtr += row * res;
  }
  return ssr;
}

}  // namespace

ShapeFit fit_super_gaussian(const IncrementProfile& p, const FitOptions& o) {
  double rh = 0;
  const Window w = fit_window(p, o, &rh);
  const ShapeFit g = fit_gaussian(p, o);
  const Eigen::Vector3d scale(g.p0, g.width, 1.0);
  Eigen::Vector3d q(1.0, 1.0, 2.0);
  Eigen::Matrix3d jtj;
  Eigen::Vector3d jtr;
  double ssr = sg_residual(w, q, scale, &jtj, &jtr), lambda = 1e-3;
  for (int it = 0; it < 300 && ssr > 0; ++it) {
    Eigen::Matrix3d lhs = jtj;
    lhs.diagonal() += lambda * jtj.diagonal();
    const Eigen::Vector3d step = lhs.ldlt().solve(jtr);
    Eigen::Vector3d trial = q + step;
    trial(1) = std::max(trial(1), 1e-3);
    trial(2) = std::clamp(trial(2), 0.3, 30.0);
    const double trial_ssr = sg_residual(w, trial, scale, nullptr, nullptr);
    if (trial_ssr < ssr) {
      const double moved = (trial - q).norm();
      q = trial;
      ssr = sg_residual(w, q, scale, &jtj, &jtr);
      lambda = std::max(lambda / 3.0, 1e-12);
      if (moved < 1e-15) break;
    } else {
      lambda *= 4.0;
      if (lambda > 1e16) break;  // no descent left: at the minimum to rounding
    }
  }
  ShapeFit fit;
  fit.shape = "super_gaussian";
  fit.kind = ShapeKind::SuperGaussian;
  fit.p0 = q(0) * scale(0);
  fit.width = q(1) * scale(1);
  fit.exponent = q(2);
  return fit;
}

// ------------------------------------------------------------- registry and quality

const std::vector<ShapeEntry>& shape_registry() {
  static const std::vector<ShapeEntry> registry = {
      {"quadratic", "p0 (1 - (r/a)^2)+, p0 and a by least squares (p0 >= 0)", &fit_quadratic},
      {"quadratic_force", "p0 (1 - (r/a)^2)+, p0 from the data peak, a = sqrt(2 F / (pi p0))",
       &fit_quadratic_force},
      {"gaussian", "p0 exp(-ln2 (r/r_half)^2), least squares", &fit_gaussian},
      {"super_gaussian", "p0 exp(-ln2 (r/r_half)^k), p0, r_half and k by least squares",
       &fit_super_gaussian},
  };
  return registry;
}

std::vector<std::string> shape_names() {
  std::vector<std::string> names;
  for (const auto& e : shape_registry()) names.emplace_back(e.name);
  return names;
}

const ShapeEntry& find_shape(std::string_view name) {
  for (const auto& e : shape_registry())
    if (name == e.name) return e;
  std::string valid;
  for (const auto& n : shape_names()) valid += (valid.empty() ? "" : ", ") + n;
  const std::string near = common::closest_match(name, shape_names());
  throw common::ConfigError(cat("unknown profile shape \"", name, "\" (valid: ", valid, ")",
                                near.empty() ? "" : cat("; did you mean \"", near, "\"?")));
}

ShapeFit fit_profile(std::string_view name, const IncrementProfile& profile,
                     const FitOptions& options) {
  return find_shape(name).fit(profile, options);
}

FitQuality assess_fit(const ShapeFit& fit, const IncrementProfile& p) {
  const double p0 = data_peak(p);
  const double rh = half_crossing(p, p0);
  double sum = 0;
  int n = 0;
  for (std::size_t i = 0; i < p.r.size() && p.r[i] < 3.0 * rh; ++i, ++n) {
    const double e = fit.value(p.r[i]) - p.dp[i];
    sum += e * e;
  }
  FitQuality q;
  q.rms = std::sqrt(sum / std::max(n, 1)) / p0;
  q.force_error = fit.force() / trapezoid_force(p.r, p.dp) - 1.0;
  q.peak_error = fit.p0 / p0 - 1.0;
  return q;
}

}  // namespace jetgroove::coupling
